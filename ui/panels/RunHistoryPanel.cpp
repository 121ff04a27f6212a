#include "ui/panels/RunHistoryPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/filters/FilterRegistry.h"
#include "io/FilterParamsWriter.h"
#include "io/RunReport.h"

namespace ghostlab::ui {

namespace {

const ImU32 kGhostColour = IM_COL32(80, 200, 120, 255);
const ImU32 kOtherColour = IM_COL32(230, 90, 80, 255);

void comparisonTable(RunHistory& history, RunHistoryPanelState& ps, RunHistoryEvents& ev) {
  constexpr ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollX |
                                    ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingFixedFit;
  const float height = std::min(ImGui::GetTextLineHeightWithSpacing() * float(history.size() + 2), 220.0f);
  if (!ImGui::BeginTable("runs", 13, flags, ImVec2(0, height))) return;
  ImGui::TableSetupScrollFreeze(2, 1);
  for (const char* h : {"#", "filter", "ghosts %", "other %", "plane err %", "inliers %", "SA", "DA", "AA", "HA",
                        "filtered %", "time s", "labels"})
    ImGui::TableSetupColumn(h);
  ImGui::TableHeadersRow();
  const RunRecord* best = history.bestByAa();
  for (const RunRecord& r : history.runs()) {
    const GhostCounts& c = r.eval.counts;
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    char id[24];
    std::snprintf(id, sizeof id, "%llu%s", static_cast<unsigned long long>(r.id), best == &r ? " *" : "");
    if (ImGui::Selectable(id, ps.selectedRun == r.id, ImGuiSelectableFlags_SpanAllColumns)) ps.selectedRun = r.id;
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.filter.c_str());
    const double values[] = {c.ghostsRemovedPct(), c.otherRemovedPct(), r.eval.planeErrorImprovementPct,
                             r.eval.planeInlierImprovementPct, c.sa(), c.da(), c.aa(), c.ha(), c.filteredPct()};
    for (double v : values) {
      ImGui::TableNextColumn();
      ImGui::Text("%.1f", v);
    }
    ImGui::TableNextColumn();
    ImGui::Text("%.3f", r.eval.seconds);
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(r.labels.c_str());
  }
  ImGui::EndTable();
  if (best) ImGui::TextDisabled("* best by AA");
  const RunRecord* sel = history.find(ps.selectedRun);
  ImGui::BeginDisabled(!sel);
  if (ImGui::Button("Re-run") && sel) ev.rerun = sel->id;
  ImGui::SameLine();
  if (ImGui::Button("Remove") && sel) history.remove(sel->id);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(160);
  ImGui::InputText("##params", ps.paramsPath, sizeof ps.paramsPath);
  ImGui::SameLine();
  if (ImGui::Button("Save parameters") && sel && sel->params) {
    try {
      io::writeFilterParams(ps.paramsPath, *sel->params);
      ps.message = std::string("parameters of run ") + std::to_string(sel->id) + " saved to " + ps.paramsPath;
    } catch (const std::exception& e) {
      ps.message = e.what();
    }
  }
  ImGui::EndDisabled();
}

// The charts' ground: a w x h box at o, grid lines at 25, 50 and 75 %, "100 %" and "0" at
// its left edge.
void percentGround(ImDrawList* dl, ImVec2 o, float w, float h) {
  dl->AddRectFilled(o, ImVec2(o.x + w, o.y + h), IM_COL32(20, 20, 24, 255));
  for (int pct = 25; pct < 100; pct += 25) {
    const float y = o.y + h - h * float(pct) / 100.0f;
    dl->AddLine(ImVec2(o.x, y), ImVec2(o.x + w, y), IM_COL32(60, 60, 70, 255));
  }
  const ImU32 text = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  dl->AddText(ImVec2(o.x + 3, o.y + 1), text, "100 %");
  dl->AddText(ImVec2(o.x + 3, o.y + h - ImGui::GetTextLineHeight() - 1), text, "0");
}

void percentLegend() {
  ImGui::TextColored(ImVec4(0.31f, 0.78f, 0.47f, 1), "ghosts removed %%");
  ImGui::SameLine();
  ImGui::TextColored(ImVec4(0.9f, 0.35f, 0.31f, 1), "other points removed %%");
}

// Grouped bars: ghosts removed % and other removed % per run, 0..100.
void removedChart(const RunHistory& history) {
  const auto bars = history.removedBars();
  const float w = ImGui::GetContentRegionAvail().x, h = 120.0f;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  percentGround(dl, o, w, h);
  const float slot = bars.empty() ? w : w / float(bars.size());
  const float bw = std::min(18.0f, slot * 0.35f);
  for (std::size_t i = 0; i < bars.size(); ++i) {
    const float x = o.x + slot * (float(i) + 0.5f);
    const float gh = h * float(std::clamp(bars[i].ghostsRemovedPct, 0.0, 100.0) / 100.0);
    const float oh = h * float(std::clamp(bars[i].otherRemovedPct, 0.0, 100.0) / 100.0);
    dl->AddRectFilled(ImVec2(x - bw, o.y + h - gh), ImVec2(x, o.y + h), kGhostColour);
    dl->AddRectFilled(ImVec2(x, o.y + h - oh), ImVec2(x + bw, o.y + h), kOtherColour);
  }
  ImGui::Dummy(ImVec2(w, h));
  if (ImGui::IsItemHovered() && !bars.empty()) {
    const float mx = ImGui::GetIO().MousePos.x - o.x;
    const std::size_t i = std::min(bars.size() - 1, std::size_t(std::max(0.0f, mx / slot)));
    ImGui::SetTooltip("%s: ghosts %.1f %%, other %.1f %%", bars[i].label.c_str(), bars[i].ghostsRemovedPct,
                      bars[i].otherRemovedPct);
  }
  percentLegend();
}

// Ghosts and other points removed % against the swept value; hovered, the value nearest
// the pointer and its figures.
void sweepPlot(const RunHistoryPanelState& ps) {
  if (ps.sweep.empty()) return;
  const float w = ImGui::GetContentRegionAvail().x, h = 140.0f;
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  percentGround(dl, o, w, h);
  const double lo = ps.sweep.front().value, hi = ps.sweep.back().value;
  const double span = hi != lo ? hi - lo : 1.0;
  auto at = [&](double v, double pct) {
    return ImVec2(o.x + float((v - lo) / span) * w, o.y + h - h * float(std::clamp(pct, 0.0, 100.0) / 100.0));
  };
  std::vector<ImVec2> g, r;
  for (const SweepPoint& p : ps.sweep) {
    g.push_back(at(p.value, p.counts.ghostsRemovedPct()));
    r.push_back(at(p.value, p.counts.otherRemovedPct()));
  }
  dl->AddPolyline(g.data(), int(g.size()), kGhostColour, 0, 2.0f);
  dl->AddPolyline(r.data(), int(r.size()), kOtherColour, 0, 2.0f);
  for (std::size_t i = 0; i < g.size(); ++i) {
    dl->AddCircleFilled(g[i], 3.0f, kGhostColour);
    dl->AddCircleFilled(r[i], 3.0f, kOtherColour);
  }
  ImGui::Dummy(ImVec2(w, h));
  if (ImGui::IsItemHovered()) {
    const float mx = ImGui::GetIO().MousePos.x;
    std::size_t near = 0;
    for (std::size_t i = 1; i < g.size(); ++i)
      if (std::abs(g[i].x - mx) < std::abs(g[near].x - mx)) near = i;
    dl->AddLine(ImVec2(g[near].x, o.y), ImVec2(g[near].x, o.y + h), IM_COL32(160, 160, 170, 255));
    const SweepPoint& p = ps.sweep[near];
    ImGui::SetTooltip("%s = %.4g: ghosts removed %.1f %%, other removed %.1f %% (SA %.1f, DA %.1f, %.2f s)",
                      ps.sweepKey.c_str(), p.value, p.counts.ghostsRemovedPct(), p.counts.otherRemovedPct(), p.counts.sa(),
                      p.counts.da(), p.seconds);
  }
  percentLegend();
  ImGui::TextDisabled("%s %s from %.3g to %.3g", ps.sweepFilter.c_str(), ps.sweepKey.c_str(), lo, hi);
}

}  // namespace

std::vector<double> sweepValues(const RunHistoryPanelState& ps) {
  return evenlySpaced(ps.sweepFrom, ps.sweepTo, std::max(1, ps.sweepCount));
}

RunHistoryEvents drawRunHistoryPanel(PanelContext& ctx, RunHistory& history, RunHistoryPanelState& ps) {
  RunHistoryEvents ev;
  if (history.empty()) {
    ImGui::TextWrapped("No runs yet. Every filter run (and every re-run after an edit) is listed here.");
  } else {
    comparisonTable(history, ps, ev);
    ImGui::Separator();
    ImGui::TextDisabled("Removed per run");
    removedChart(history);
    ImGui::Separator();
    ImGui::SetNextItemWidth(200);
    ImGui::InputText("##export", ps.exportPath, sizeof ps.exportPath);
    ImGui::SameLine();
    if (ImGui::Button("Export (.csv, .json, .md)")) {
      try {
        io::writeRunReport(ps.exportPath, history, ctx.source);
        ps.message = std::string("run history written to ") + ps.exportPath;
      } catch (const std::exception& e) {
        ps.message = e.what();
      }
    }
  }
  if (!ps.message.empty()) ImGui::TextWrapped("%s", ps.message.c_str());

  ImGui::Separator();
  ImGui::TextDisabled("Sweep one parameter");
  if (ImGui::BeginCombo("filter", ps.sweepFilter.c_str())) {
    for (const char* n : {"frequency", "visibility", "position", "direction", "body", "occupancy", "vfa"})
      if (ImGui::Selectable(n, ps.sweepFilter == n)) ps.sweepFilter = n;
    ImGui::EndCombo();
  }
  char key[64];
  std::snprintf(key, sizeof key, "%s", ps.sweepKey.c_str());
  if (ImGui::InputText("parameter", key, sizeof key)) ps.sweepKey = key;
  ImGui::DragFloat("from", &ps.sweepFrom, 0.01f);
  ImGui::DragFloat("to", &ps.sweepTo, 0.01f);
  ImGui::SliderInt("values", &ps.sweepCount, 2, 32);
  bool valid = true;
  try {
    parameterSetter(*makeFilter(ps.sweepFilter), ps.sweepKey);
  } catch (const std::exception& e) {
    valid = false;
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", e.what());
  }
  bool running = false;
  for (const auto& j : ctx.jobs) running |= j.title.rfind("sweep ", 0) == 0;
  ImGui::BeginDisabled(!valid || running || !ctx.session || !ctx.session->hasTruth());
  if (ImGui::Button("Run sweep")) ev.sweepRequested = true;
  ImGui::EndDisabled();
  if (ctx.session && !ctx.session->hasTruth()) ImGui::TextDisabled("(the sweep needs a truth layer)");
  sweepPlot(ps);
  return ev;
}

}  // namespace ghostlab::ui
