// Metrics tab: the paper-style table of the runs so far (seed 1's Tables 2 and 4, plus the
// DynamicMap benchmark's SA/DA/AA/HA and the floor-plane figures).
#include <imgui.h>

#include "ui/panels/Panels.h"

namespace ghostlab::ui {

void drawMetricsTab(PanelContext& ctx) {
  if (ctx.metrics.empty()) {
    ImGui::TextWrapped("No runs yet. Run a filter from the Filters tab or the Filters menu.");
    return;
  }
  constexpr ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollX |
                                    ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("metrics", 10, flags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  for (const char* h : {"filter", "ghosts %", "other %", "filtered %", "SA", "DA", "AA", "HA", "plane err mm", "time s"})
    ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  for (const auto& row : ctx.metrics) {
    const auto& c = row.eval.counts;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(row.filter.c_str());
    const double values[] = {c.ghostsRemovedPct(), c.otherRemovedPct(), c.filteredPct(), c.sa(), c.da(), c.aa(), c.ha()};
    for (double v : values) {
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", v);
    }
    ImGui::TableNextColumn();
    if (row.eval.after.found) ImGui::Text("%.1f -> %.1f", row.eval.before.meanErrorMm, row.eval.after.meanErrorMm);
    else ImGui::TextDisabled("-");
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", row.eval.seconds);
  }
  ImGui::EndTable();
}

}  // namespace ghostlab::ui
