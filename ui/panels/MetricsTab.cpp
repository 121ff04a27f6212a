// Metrics tab: the paper-style table of the runs so far (seed 1's Tables 2 and 4, plus the
// DynamicMap benchmark's SA/DA/AA/HA and the floor-plane figures).
#include <imgui.h>

#include "ui/panels/Panels.h"
#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

namespace {
// Hand labels against the simulator's truth, when both exist: the class summary.
void handVsTruth(PanelContext& ctx) {
  if (!ctx.labeling || !ctx.labeling->confusion()) return;
  const labels::ConfusionSummary c = ctx.labeling->confusion()->summary();
  if (!ImGui::CollapsingHeader("Hand labels vs truth", ImGuiTreeNodeFlags_DefaultOpen)) return;
  if (ImGui::BeginTable("confusion", 3, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit)) {
    for (const char* h : {"truth \\ hand", "ghost", "static"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    const std::uint64_t rows[2][2] = {{c.ghostAsGhost, c.ghostAsStatic}, {c.staticAsGhost, c.staticAsStatic}};
    const char* names[2] = {"ghost", "static"};
    for (int r = 0; r < 2; ++r) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(names[r]);
      for (int k = 0; k < 2; ++k) {
        ImGui::TableNextColumn();
        ImGui::Text("%llu", static_cast<unsigned long long>(rows[r][k]));
      }
    }
    ImGui::EndTable();
  }
  ImGui::Text("compared %llu | unlabeled %llu | wrong robot %llu", static_cast<unsigned long long>(c.compared()),
              static_cast<unsigned long long>(c.unlabeled), static_cast<unsigned long long>(c.wrongRobot));
  ImGui::Text("agreement %.1f %% | kappa %.3f", 100.0 * c.agreement(), c.kappa());
}
}  // namespace

void drawMetricsTab(PanelContext& ctx) {
  handVsTruth(ctx);
  if (ctx.metrics.empty()) {
    ImGui::TextWrapped("No runs yet. Run a filter from the Filters tab or the Filters menu.");
    return;
  }
  constexpr ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollX |
                                    ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("metrics", 10, flags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
  ImGui::TableSetupScrollFreeze(1, 1);
  struct Column {
    const char* name;
    const char* meaning;
  };
  static constexpr Column columns[] = {
      {"filter", "The filter (or pipeline) and the run"},
      {"ghosts %", "Ghosts removed: removed ghosts / ghosts (higher is better)"},
      {"other %", "Other points removed: removed static / static (lower is better)"},
      {"filtered %", "Points removed: removed / all points"},
      {"SA", "Static accuracy: static points kept, 100 - other % (KTH DynamicMap benchmark)"},
      {"DA", "Dynamic accuracy: ghosts removed, = ghosts % (KTH DynamicMap benchmark)"},
      {"AA", "Associated accuracy: sqrt(SA DA)"},
      {"HA", "Harmonic accuracy: 2 SA DA / (SA + DA)"},
      {"plane err mm", "The fitted floor plane's mean error over its inliers (RANSAC), before -> after the filter"},
      {"time s", "Wall time of the run"},
  };
  for (const Column& c : columns) ImGui::TableSetupColumn(c.name);
  // The header row by hand, so that each header explains its column when hovered.
  ImGui::TableNextRow(ImGuiTableRowFlags_Headers);
  for (const Column& c : columns) {
    ImGui::TableNextColumn();
    ImGui::TableHeader(c.name);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.meaning);
  }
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
