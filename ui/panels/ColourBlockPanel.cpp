#include "ui/panels/ColourBlockPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "ui/panels/PanelWindow.h"

namespace ghostlab::ui {

namespace {

const char* kChannel[3] = {"r", "g", "b"};

void refreshHistogram(PanelContext& ctx, ColourBlockPanelState& ps) {
  if (!ctx.session) {
    ps.histogram.reset();
    return;
  }
  const bool stale = !ps.histogram || ps.histogramOf != ctx.session ||
                     ps.histogramPoints != ctx.session->pointCount() || ps.histogram->bins() != ps.bins;
  if (!stale) return;
  ps.histogram.emplace(ctx.session->cloud(), ps.bins);
  ps.histogramOf = ctx.session;
  ps.histogramPoints = ctx.session->pointCount();
}

// Recomputed only when the block, its index or the spotlights changed (a pass over the cloud).
void refreshHighlight(PanelContext& ctx, const VfaEditor& editor, ColourBlockPanelState& ps,
                      const std::vector<Eigen::AlignedBox3f>& spotlights) {
  const bool valid = ctx.session && ps.highlight && ps.selected >= 0 && ps.selected < int(editor.colourBlocks.size());
  std::vector<float> key;
  if (valid) {
    const ColourBlock& b = editor.colourBlocks.block(std::size_t(ps.selected));
    key = {float(ps.selected), float(b.min.r), float(b.min.g), float(b.min.b), float(b.max.r), float(b.max.g),
           float(b.max.b), float(ctx.session->pointCount()), float(editor.colourBlocks.size())};
    for (const auto& s : spotlights) {
      key.insert(key.end(), s.min().data(), s.min().data() + 3);
      key.insert(key.end(), s.max().data(), s.max().data() + 3);
    }
  }
  if (key == ps.highlightKey && ps.highlightOf == ctx.session) return;
  ps.highlightKey = key;
  ps.highlightOf = ctx.session;
  ps.highlightMask.clear();
  ps.highlightCount = ps.highlightOnly = 0;
  if (!ctx.session || !ps.highlight || ps.selected < 0 || ps.selected >= int(editor.colourBlocks.size())) return;
  const BlockEffect e = blockEffect(ctx.session->cloud(), spotlights, editor.colourBlocks.blocks(), std::size_t(ps.selected));
  ps.highlightMask = e.removed;
  ps.highlightCount = e.count;
  ps.highlightOnly = e.onlyThisBlock;
}

// The distribution on channels (a, b) as a log-scaled heat map, blocks drawn over it.
void distributionView(const ColourBlockPanelState& ps, const std::vector<ColourBlock>& blocks) {
  if (!ps.histogram) return;
  const ColourHistogram& h = *ps.histogram;
  const float side = std::min(ImGui::GetContentRegionAvail().x, 260.0f);
  const ImVec2 o = ImGui::GetCursorScreenPos();
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(o, ImVec2(o.x + side, o.y + side), IM_COL32(20, 20, 24, 255));
  const float cell = side / float(h.bins());
  const double top = std::log1p(double(std::max<std::size_t>(1, h.maxPlaneCount(ps.planeA, ps.planeB))));
  for (int ia = 0; ia < h.bins(); ++ia)
    for (int ib = 0; ib < h.bins(); ++ib) {
      const std::size_t n = h.cell(ps.planeA, ps.planeB, ia, ib);
      if (!n) continue;
      const float v = float(std::log1p(double(n)) / top);
      // Cell colour: the bin's own colour on the two channels (third at mid grey), brightness by count.
      float rgb[3] = {0.5f, 0.5f, 0.5f};
      rgb[ps.planeA] = (float(ia) + 0.5f) / float(h.bins());
      rgb[ps.planeB] = (float(ib) + 0.5f) / float(h.bins());
      const ImU32 col = ImGui::ColorConvertFloat4ToU32(ImVec4(rgb[0] * v, rgb[1] * v, rgb[2] * v, 1));
      // Channel a along x, channel b upwards.
      const ImVec2 p0(o.x + float(ia) * cell, o.y + side - float(ib + 1) * cell);
      dl->AddRectFilled(p0, ImVec2(p0.x + cell, p0.y + cell), col);
    }
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const auto [a0, a1] = h.binRange(blocks[k], ps.planeA);
    const auto [b0, b1] = h.binRange(blocks[k], ps.planeB);
    const Rgb8 sw = swatchOf(blocks[k]);
    const ImU32 col = int(k) == ps.selected ? IM_COL32(255, 255, 255, 255) : IM_COL32(sw.r, sw.g, sw.b, 255);
    dl->AddRect(ImVec2(o.x + float(a0) * cell, o.y + side - float(b1 + 1) * cell),
                ImVec2(o.x + float(a1 + 1) * cell, o.y + side - float(b0) * cell), col, 0.0f, 0,
                int(k) == ps.selected ? 2.5f : 1.5f);
  }
  ImGui::Dummy(ImVec2(side, side));
  ImGui::TextDisabled("%s across, %s up; %zu points, log scale", kChannel[ps.planeA], kChannel[ps.planeB], h.points());
}

}  // namespace

EditorEvents drawColourBlockPanel(PanelContext& ctx, VfaEditor& editor, ColourBlockPanelState& ps,
                                  const std::vector<Eigen::AlignedBox3f>& spotlights) {
  EditorEvents ev;
  ColourBlockSet& set = editor.colourBlocks;
  if (ImGui::RadioButton("automatic (robots' side colours)", editor.autoColourBlocks)) {
    editor.autoColourBlocks = true;
    ev.changed = true;
  }
  if (ImGui::RadioButton("edited blocks", !editor.autoColourBlocks)) {
    editor.autoColourBlocks = false;
    ev.changed = true;
  }
  if (editor.autoColourBlocks && ImGui::SliderFloat("automatic k", &editor.colourFit.k, 0.0f, 4.0f, "%.2f"))
    ev.changed = true;

  ImGui::BeginDisabled(editor.autoColourBlocks);
  if (ctx.session && ImGui::Button("Start from the automatic blocks")) {
    editor.takeAutomaticColourBlocks(*ctx.session);
    ev.changed = true;
  }
  if (ImGui::Button("Add block")) {
    ps.selected = int(set.add(ColourBlock{{0, 0, 0}, {32, 32, 32}}));
    ev.changed = true;
  }
  ImGui::SameLine();
  const bool haveSel = ps.selected >= 0 && ps.selected < int(set.size());
  ImGui::BeginDisabled(!haveSel);
  if (ImGui::Button("Duplicate")) {
    ps.selected = int(set.duplicate(std::size_t(ps.selected)));
    ev.changed = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Delete")) {
    set.remove(std::size_t(ps.selected));
    ps.selected = std::min(ps.selected, int(set.size()) - 1);
    ev.changed = true;
  }
  ImGui::EndDisabled();

  // Fit from selection.
  ImGui::Separator();
  ImGui::TextDisabled("Fit from selection");
  ImGui::SliderFloat("k (SD)", &ps.fitK, 0.0f, 4.0f, "%.2f");
  ImGui::SliderFloat("min half-width", &ps.fitMinHalfWidth, 0.0f, 64.0f, "%.0f");
  const auto& sel = ctx.state.selectedPoints;
  ImGui::BeginDisabled(!ctx.session || sel.empty());
  try {
    if (ImGui::Button("Fit new block")) {
      ps.selected = int(set.addFitted(ctx.session->cloud(), sel, ps.fitK, ps.fitMinHalfWidth));
      ev.changed = true;
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!haveSel);
    if (ImGui::Button("Refit selected block")) {
      set.refit(std::size_t(ps.selected), ctx.session->cloud(), sel, ps.fitK, ps.fitMinHalfWidth);
      ev.changed = true;
    }
    ImGui::EndDisabled();
  } catch (const std::exception& e) {
    ps.error = e.what();
  }
  ImGui::EndDisabled();
  ImGui::TextDisabled("%zu points selected", sel.size());
  if (!ps.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", ps.error.c_str());

  // The list.
  ImGui::Separator();
  ImGui::TextDisabled("Blocks");
  for (std::size_t i = 0; i < set.size(); ++i) {
    ImGui::PushID(int(i));
    const ColourBlock& b = set.block(i);
    ImGui::ColorButton("##min", toImColour(b.min), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine(0, 2);
    ImGui::ColorButton("##mid", toImColour(swatchOf(b)), 0, ImVec2(14, 14));
    ImGui::SameLine(0, 2);
    ImGui::ColorButton("##max", toImColour(b.max), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    char label[32];
    std::snprintf(label, sizeof label, "block %zu", i);
    if (ImGui::Selectable(label, ps.selected == int(i))) ps.selected = int(i);
    for (int side = 0; side < 2; ++side) {
      const Rgb8 c = side ? b.max : b.min;
      int v[3] = {c.r, c.g, c.b};
      if (ImGui::DragInt3(side ? "max" : "min", v, 0.5f, 0, 255)) {
        for (int ch = 0; ch < 3; ++ch) set.setBound(i, ch, side == 1, v[ch]);
        ev.changed = true;
      }
    }
    ImGui::PopID();
  }
  ImGui::EndDisabled();

  // The distribution with the blocks over it.
  ImGui::Separator();
  ImGui::TextDisabled("Colour distribution");
  int plane = ps.planeA == 0 ? (ps.planeB == 1 ? 0 : 1) : 2;
  if (ImGui::Combo("channels", &plane, "r - g\0r - b\0g - b\0")) {
    ps.planeA = plane == 2 ? 1 : 0;
    ps.planeB = plane == 0 ? 1 : 2;
  }
  ImGui::SliderInt("bins", &ps.bins, 8, 64);
  refreshHistogram(ctx, ps);
  distributionView(ps, set.blocks());

  ImGui::Checkbox("highlight the points the selected block removes", &ps.highlight);
  refreshHighlight(ctx, editor, ps, spotlights);
  if (!ps.highlightMask.empty())
    ImGui::Text("removes %zu lit points (%zu held by no other block)", ps.highlightCount, ps.highlightOnly);
  return ev;
}

}  // namespace ghostlab::ui
