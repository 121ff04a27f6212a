// Bottom line: points, drawn, selected, labeled, fps, LOD and the backend.
#include <cstdio>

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
  char detail[48] = "";
  if (ctx.stats.coarse) std::snprintf(detail, sizeof detail, " (LOD)");
  else if (ctx.stats.fillSteps)
    std::snprintf(detail, sizeof detail, " (filling in %zu/%zu)", ctx.stats.fillStep, ctx.stats.fillSteps);
  // At rest the window waits for input between frames: the rate would be the wait's.
  char rate[48];
  if (ctx.stats.idle) std::snprintf(rate, sizeof rate, "at rest (last frame %.0f ms)", ctx.stats.workMs);
  else std::snprintf(rate, sizeof rate, "%.1f fps (%.0f ms)", ctx.stats.fps, ctx.stats.frameMs);
  ImGui::Text("points %zu | drawn %zu%s | selected %zu | labeled %zu | %s | recolour %.1f ms | %s", total,
              ctx.stats.drawnPoints, detail, ctx.selected, labeled, rate, ctx.stats.lastRecolourMs, ctx.backend.c_str());
  ImGui::End();
}

}  // namespace ghostlab::ui
