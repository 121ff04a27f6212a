// Bottom line: points, drawn, selected, labeled, fps, LOD and the backend.
#include <imgui.h>

#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawStatusBar(PanelContext& ctx, const PanelRect& r) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6, 3));
  const bool open = beginDocked("##status", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  ImGui::PopStyleVar();
  if (!open) {
    ImGui::End();
    return;
  }
  const std::size_t total = ctx.session ? ctx.session->pointCount() : 0;
  std::size_t labeled = 0;
  if (ctx.handCounts) labeled = ctx.handCounts->ghosts + ctx.handCounts->staticPts;
  ImGui::Text("points %zu | drawn %zu%s | selected %zu | labeled %zu | %.1f fps (%.0f ms) | recolour %.1f ms | %s",
              total, ctx.stats.drawnPoints, ctx.stats.coarse ? " (LOD)" : "", ctx.selected, labeled, ctx.stats.fps,
              ctx.stats.frameMs, ctx.stats.lastRecolourMs, ctx.backend.c_str());
  ImGui::End();
}

}  // namespace ghostlab::ui
