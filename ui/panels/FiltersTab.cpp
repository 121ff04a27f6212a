// Filters tab: pick a filter, run it in the background (progress and cancel in the view),
// see its outcome coloured against the truth.
#include <imgui.h>

#include "core/filters/FilterRegistry.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

namespace {
const char* describe(const std::string& name) {
  if (name == "frequency") return "Remove points in sparsely hit voxels (mean - k sd of the voxel counts).";
  if (name == "visibility") return "Remove points above another occupied voxel of their column.";
  if (name == "position") return "Remove points near another robot's reported position.";
  if (name == "direction") return "Remove points in a cone towards each other robot.";
  if (name == "fd") return "Frequency and direction together (the paper's best laser filter).";
  if (name == "vfa") return "Visual focus of attention: keep points in spotlights and outside colour blocks.";
  if (name == "occupancy") return "Free-space carving with the occupancy list (seed 2).";
  if (name == "body") return "Remove points inside the robots' body boxes at their scan time.";
  if (name == "ghostlab") return "GhostLab's best pipeline.";
  return "";
}
}  // namespace

void drawFiltersTab(PanelContext& ctx) {
  AppState& s = ctx.state;
  const auto names = filterNames();
  if (s.filterName.empty() && !names.empty()) s.filterName = names.front();
  ImGui::TextDisabled("Filter");
  for (const auto& n : names) {
    if (n == "pipeline") continue;
    if (ImGui::RadioButton(n.c_str(), s.filterName == n)) s.filterName = n;
    if (ImGui::IsItemHovered() && *describe(n)) ImGui::SetTooltip("%s", describe(n));
  }
  ImGui::Separator();
  ImGui::TextWrapped("%s", describe(s.filterName));
  ImGui::TextWrapped("Parameters: the defaults of the filter registry (the paper's where it gives them).");
  const bool canRun = ctx.session && ctx.session->pointCount() > 0;
  bool running = false;
  for (const auto& j : ctx.jobs) running |= j.title.rfind("filter ", 0) == 0;
  ImGui::BeginDisabled(!canRun || running);
  if (ImGui::Button("Run", ImVec2(-1, 0))) ctx.commands.runFilter(s.filterName);
  ImGui::EndDisabled();
  if (running) ImGui::TextDisabled("running... (cancel in the view)");
  if (!ctx.metrics.empty()) {
    const auto& last = ctx.metrics.back();
    ImGui::Separator();
    ImGui::Text("Last run: %s", last.filter.c_str());
    ImGui::Text("ghosts removed %.1f %%, other removed %.1f %%", last.eval.counts.ghostsRemovedPct(),
                last.eval.counts.otherRemovedPct());
    ImGui::Text("%zu of %zu points removed in %.2f s", last.eval.counts.removed, last.eval.counts.points,
                last.eval.seconds);
    if (s.colourMode != "outcome" && ImGui::Button("Colour by outcome")) {
      s.colourMode = "outcome";
      ctx.commands.stateChanged();
    }
  }
}

}  // namespace ghostlab::ui
