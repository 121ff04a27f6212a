#include "ui/panels/SpotlightPanel.h"

#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace ghostlab::ui {

namespace {

bool constructionControls(SpotlightParams& p) {
  bool changed = false;
  // Sliders as wide as leaves room for the longest label beside them.
  const float label = ImGui::CalcTextSize("d: most distant (%)").x + ImGui::GetStyle().ItemInnerSpacing.x;
  ImGui::PushItemWidth(std::max(80.0f, ImGui::GetContentRegionAvail().x - label));
  changed |= ImGui::SliderInt("slices n", &p.slices, 1, 12);
  changed |= ImGui::SliderFloat("slice angle (deg)", &p.sliceAngleDeg, 5.0f, 90.0f, "%.0f");
  changed |= ImGui::SliderFloat("thickness w (m)", &p.thickness, 0.02f, 1.0f, "%.2f");
  float d = p.distantFraction * 100.0f;
  if (ImGui::SliderFloat("d: most distant (%)", &d, 1.0f, 100.0f, "%.0f")) {
    p.distantFraction = d / 100.0f;
    changed = true;
  }
  changed |= ImGui::SliderFloat("padding (m)", &p.padding, 0.0f, 0.3f, "%.2f");
  changed |= ImGui::SliderInt("poses per robot", &p.posesPerRobot, 1, 32);
  ImGui::PopItemWidth();
  return changed;
}

void stepsView(PanelContext& ctx, VfaEditor& editor, SpotlightPanelState& ps, EditorEvents& ev) {
  if (ImGui::Button("Trace the construction") && ctx.session) {
    try {
      ps.steps = SpotlightSteps::build(*ctx.session, editor.construction);
      ps.step = 0;
      ps.showSteps = true;
      ps.error.clear();
    } catch (const std::exception& e) {
      ps.steps.reset();
      ps.error = e.what();
    }
  }
  if (!ps.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", ps.error.c_str());
  if (!ps.steps || ps.steps->stepCount() == 0) return;
  const int last = int(ps.steps->stepCount()) - 1;
  ImGui::Checkbox("show in view", &ps.showSteps);
  ImGui::SameLine();
  if (ImGui::ArrowButton("prev", ImGuiDir_Left) && ps.step > 0) --ps.step;
  ImGui::SameLine();
  if (ImGui::ArrowButton("next", ImGuiDir_Right) && ps.step < last) ++ps.step;
  ImGui::SameLine();
  ImGui::SetNextItemWidth(-1);
  ImGui::SliderInt("##step", &ps.step, 0, last, "step %d");
  ps.step = std::clamp(ps.step, 0, last);
  const SpotlightSlice& s = ps.steps->step(std::size_t(ps.step));
  ImGui::TextWrapped("%s", ps.steps->describe(std::size_t(ps.step)).c_str());
  ImGui::TextDisabled("%zu slice points, %zu distant points chosen", s.points.size(), s.distant.size());
  ImGui::Text("After merging: %zu boxes", ps.steps->result().size());
  if (ImGui::Button("Edit these boxes")) {
    editor.spotlights = ps.steps->toSet();
    editor.autoSpotlights = false;
    ev.changed = true;
  }
}

void boxList(PanelContext& ctx, VfaEditor& editor, SpotlightPanelState& ps, EditorEvents& ev) {
  SpotlightSet& set = editor.spotlights;
  if (ImGui::Button("Add box")) {
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    if (ctx.session && ctx.session->pointCount() > 0) c = ctx.session->cloud().bounds().center();
    ps.selected = int(set.addAt(c, Eigen::Vector3f::Constant(1.0f)));
    ev.changed = true;
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(ps.selected < 0 || ps.selected >= int(set.size()));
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
  if (ctx.session && ImGui::Button("Start from the automatic boxes")) {
    try {
      editor.takeAutomaticSpotlights(*ctx.session);
      ev.changed = true;
    } catch (const std::exception& e) {
      ps.error = e.what();
    }
  }
  for (std::size_t i = 0; i < set.size(); ++i) {
    ImGui::PushID(int(i));
    char label[32];
    std::snprintf(label, sizeof label, "box %zu", i);
    if (ImGui::Selectable(label, ps.selected == int(i))) ps.selected = int(i);
    Eigen::Vector3f lo = set.box(i).min(), hi = set.box(i).max();
    bool edited = ImGui::DragFloat3("min", lo.data(), 0.01f, 0.0f, 0.0f, "%.3f");
    edited |= ImGui::DragFloat3("max", hi.data(), 0.01f, 0.0f, 0.0f, "%.3f");
    if (edited) {
      set.setBounds(i, lo, hi);
      ev.changed = true;
    }
    ImGui::PopID();
  }
}

}  // namespace

EditorEvents drawSpotlightPanel(PanelContext& ctx, VfaEditor& editor, SpotlightPanelState& ps) {
  EditorEvents ev;
  if (ImGui::RadioButton("automatic (slices around each robot)", editor.autoSpotlights)) {
    editor.autoSpotlights = true;
    ev.changed = true;
  }
  if (ImGui::RadioButton("edited boxes", !editor.autoSpotlights)) {
    editor.autoSpotlights = false;
    ev.changed = true;
  }
  if (ImGui::CollapsingHeader("Construction", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::PushID("construction");
    if (constructionControls(editor.construction) && editor.autoSpotlights) ev.changed = true;
    stepsView(ctx, editor, ps, ev);
    ImGui::PopID();
  }
  if (ImGui::CollapsingHeader("Boxes", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::BeginDisabled(editor.autoSpotlights);
    boxList(ctx, editor, ps, ev);
    ImGui::EndDisabled();
  }
  return ev;
}

}  // namespace ghostlab::ui
