// Right panel: tabs (Filters, Metrics; Spotlights, Colour blocks and Map come with their
// editors).
#include <imgui.h>

#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawRightPanel(PanelContext& ctx, const PanelRect& r) {
  if (!beginDocked("##right", r, ImGuiWindowFlags_NoTitleBar)) {
    ImGui::End();
    return;
  }
  if (ImGui::BeginTabBar("tabs")) {
    AppState& s = ctx.state;
    const ImGuiTabItemFlags fFlags = s.rightTab == RightTab::Filters ? ImGuiTabItemFlags_SetSelected : 0;
    const ImGuiTabItemFlags mFlags = s.rightTab == RightTab::Metrics ? ImGuiTabItemFlags_SetSelected : 0;
    const bool force = ctx.selectTab;  // select the state's tab (first frame), then follow clicks
    if (ImGui::BeginTabItem("Filters", nullptr, force ? fFlags : 0)) {
      if (!force) s.rightTab = RightTab::Filters;
      drawFiltersTab(ctx);
      ImGui::EndTabItem();
    }
    if (ImGui::BeginTabItem("Metrics", nullptr, force ? mFlags : 0)) {
      if (!force) s.rightTab = RightTab::Metrics;
      drawMetricsTab(ctx);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace ghostlab::ui
