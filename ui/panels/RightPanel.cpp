// Right panel: tabs (Filters, Metrics; Spotlights, Colour blocks, Runs, Map and Connect when
// the viewer passes their states in).
#include <imgui.h>

#include "ui/panels/ConnectPanel.h"
#include "ui/panels/EditorTabs.h"
#include "ui/panels/MapPanel.h"
#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawRightPanel(PanelContext& ctx, const PanelRect& r) {
  if (!beginDocked("##right", r, ImGuiWindowFlags_NoTitleBar)) {
    ImGui::End();
    return;
  }
  // Eight tabs do not fit the panel at readable widths: keep full labels, scroll the bar
  // and offer the list of tabs in a pop-up.
  if (ImGui::BeginTabBar("tabs", ImGuiTabBarFlags_FittingPolicyScroll | ImGuiTabBarFlags_TabListPopupButton)) {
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
    // A tab opened by the state (first frame) or by a click.
    auto tab = [&](const char* label, RightTab t) {
      const bool open = ImGui::BeginTabItem(label, nullptr, force && s.rightTab == t ? ImGuiTabItemFlags_SetSelected : 0);
      if (open && !force) s.rightTab = t;
      return open;
    };
    if (EditorTabs* e = ctx.editorTabs) {
      if (tab("Spotlights", RightTab::Spotlights)) {
        e->spotlightEvents = drawSpotlightPanel(ctx, e->editor, e->spotlights);
        ImGui::EndTabItem();
      }
      if (tab("Colour blocks", RightTab::ColourBlocks)) {
        e->colourBlockEvents = drawColourBlockPanel(ctx, e->editor, e->colourBlocks, e->spotlightsInUse);
        ImGui::EndTabItem();
      }
      if (tab("Runs", RightTab::Runs)) {
        e->runEvents = drawRunHistoryPanel(ctx, e->history, e->runs);
        ImGui::EndTabItem();
      }
    }
    if (ctx.mapTab && tab("Map", RightTab::Map)) {
      drawMapPanel(ctx, *ctx.mapTab);
      ImGui::EndTabItem();
    }
    if (ctx.connectTab && tab("Connect", RightTab::Connect)) {
      drawConnectPanel(ctx, *ctx.connectTab);
      ImGui::EndTabItem();
    }
    if (ctx.labeling && tab("Labels", RightTab::Labels)) {
      drawLabelsTab(ctx);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  ImGui::End();
}

}  // namespace ghostlab::ui
