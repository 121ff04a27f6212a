// Filters tab: pick a filter, run it in the background (progress and cancel in the view),
// see its outcome coloured against the truth; below, the picked filter's parameters as a
// form (core/analysis/FilterParamsForm, one row per parameter from core/filters/
// FilterParameters), "Reset to defaults", and saving or loading the parameters as the JSON
// `ghostlab filter --params` reads. The viewer re-runs the filter after a short pause when
// a value changes (ui/app/EditorBinding).
#include <imgui.h>

#include <cfloat>
#include <cmath>
#include <cstdio>

#include "core/filters/FilterRegistry.h"
#include "ui/panels/EditorTabs.h"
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
  if (name == "recommended")
    return "The recommended default: robot bodies, and calibrated carving near team-mates (what ghostlab filter runs).";
  return "A pipeline loaded from a parameter file.";
}

const ImVec4 kChanged(1.0f, 0.82f, 0.35f, 1.0f);  // a value away from its default
const ImVec4 kError(1.0f, 0.45f, 0.4f, 1.0f);

std::string rowLabel(const FormField& f) {
  return f.spec->unit.empty() ? f.spec->label : f.spec->label + " (" + f.spec->unit + ")";
}

void fieldTooltip(const FormField& f) {
  if (!ImGui::IsItemHovered()) return;
  const ParameterSpec& s = *f.spec;
  ImGui::BeginTooltip();
  ImGui::PushTextWrapPos(ImGui::GetFontSize() * 22.0f);
  ImGui::TextUnformatted(s.help.c_str());
  if (s.type == ParameterType::Choice)
    ImGui::TextDisabled("one of: %s; default %s", s.rangeText().c_str(), s.choices[std::size_t(f.defaultValue)].c_str());
  else
    ImGui::TextDisabled("valid %s; default %.*f", s.rangeText().c_str(), s.decimals, f.defaultValue);
  ImGui::TextDisabled("JSON key \"%s\"", f.key.c_str());
  ImGui::PopTextWrapPos();
  ImGui::EndTooltip();
}

/// The widget of one field; true when the user changed it (the form is set).
bool fieldWidget(FilterParamsForm& form, const FormField& f) {
  const ParameterSpec& s = *f.spec;
  ImGui::SetNextItemWidth(-FLT_MIN);
  bool changed = false;
  if (s.type == ParameterType::Choice) {
    int v = int(f.value);
    const char* shown = s.choices[std::size_t(v)].c_str();
    if (ImGui::BeginCombo("##v", shown)) {
      for (std::size_t i = 0; i < s.choices.size(); ++i)
        if (ImGui::Selectable(s.choices[i].c_str(), int(i) == v)) changed = form.set(f.key, double(i));
      ImGui::EndCombo();
    }
  } else if (s.type == ParameterType::Integer) {
    int v = int(f.value);
    const int step = std::max(1, int(std::lround(s.step)));
    if (ImGui::InputInt("##v", &v, step, step * 10)) changed = form.set(f.key, double(v));
  } else {
    float v = float(f.value);
    const double inside = std::pow(10.0, -s.decimals);
    // No lower bound in the file format: the widget stops at -1e6 (a drag's range must be finite).
    const float lo = s.unboundedBelow ? -1e6f : float(s.minOpen ? s.min + inside : s.min);
    const float hi = float(s.maxOpen ? s.max - inside : s.max);
    char format[16];
    std::snprintf(format, sizeof format, "%%.%df", s.decimals);
    if (ImGui::DragFloat("##v", &v, float(s.step), lo, hi, format, ImGuiSliderFlags_AlwaysClamp))
      changed = form.set(f.key, double(v));
  }
  fieldTooltip(f);
  return changed;
}

void parameterForm(EditorTabs& e) {
  FilterParamsForm& form = e.form;
  const std::vector<FormField> fields = form.fields();
  ImGui::Separator();
  ImGui::TextDisabled("Parameters of %s", form.selected().c_str());
  if (form.selected() == "vfa") {
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("(the spotlight boxes and colour blocks: in their own tabs)");
    ImGui::PopStyleColor();
  }
  std::string section;
  bool atDefaults = true;
  if (ImGui::BeginTable("params", 2, ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthStretch, 1.1f);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    for (const FormField& f : fields) {
      if (f.section != section) {
        section = f.section;
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", section.c_str());
      }
      const bool isDefault = f.value == f.defaultValue;
      atDefaults &= isDefault;
      ImGui::PushID(f.key.c_str());
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::AlignTextToFramePadding();
      const std::string label = rowLabel(f);
      if (isDefault) ImGui::TextUnformatted(label.c_str());
      else ImGui::TextColored(kChanged, "%s", label.c_str());
      fieldTooltip(f);
      ImGui::TableNextColumn();
      fieldWidget(form, f);
      ImGui::PopID();
    }
    ImGui::EndTable();
  }
  if (fields.empty()) ImGui::TextDisabled("(no parameters)");
  ImGui::BeginDisabled(atDefaults);
  if (ImGui::Button("Reset to defaults")) form.resetToDefaults();
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Every parameter of %s back to the registry's default%s.", form.selected().c_str(),
                      form.selected() == "vfa" ? " (boxes and blocks stay)" : "");
  ImGui::SameLine();
  ImGui::TextDisabled(atDefaults ? "(defaults)" : "(changed values in colour)");

  ImGui::Separator();
  ImGui::TextDisabled("Parameter file (ghostlab filter --params)");
  ImGui::SetNextItemWidth(-FLT_MIN);
  ImGui::InputText("##paramsPath", e.filters.paramsPath, sizeof e.filters.paramsPath);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("A .json path, relative to the working directory");
  if (ImGui::Button("Save parameters...")) e.filterEvents.save = true;
  ImGui::SameLine();
  if (ImGui::Button("Load parameters...")) e.filterEvents.load = true;
  if (!e.filters.message.empty()) {
    if (e.filters.messageIsError) ImGui::PushStyleColor(ImGuiCol_Text, kError);
    ImGui::TextWrapped("%s", e.filters.message.c_str());
    if (e.filters.messageIsError) ImGui::PopStyleColor();
  }
}
}  // namespace

void drawFiltersTab(PanelContext& ctx) {
  AppState& s = ctx.state;
  EditorTabs* e = ctx.editorTabs;
  std::vector<std::string> names;
  if (e) {
    names = e->form.names();
  } else {
    for (const auto& n : filterNames())
      if (n != "pipeline") names.push_back(n);
    if (s.filterName.empty() && !names.empty()) s.filterName = names.front();
  }
  // The form's pick (the viewer has it follow a pick made elsewhere, such as the menu's).
  std::string picked = e ? e->form.selected() : s.filterName;
  ImGui::TextDisabled("Filter");
  for (const auto& n : names) {
    if (ImGui::RadioButton(n.c_str(), picked == n)) {
      s.filterName = picked = n;
      if (e) e->form.select(n);
    }
    if (ImGui::IsItemHovered() && *describe(n)) ImGui::SetTooltip("%s", describe(n));
  }
  ImGui::Separator();
  ImGui::TextWrapped("%s", describe(picked));
  ImGui::TextWrapped(e ? "Parameters below: a change re-runs the filter after a short pause."
                       : "Parameters: the defaults of the filter registry (the paper's where it gives them).");
  const bool canRun = ctx.session && ctx.session->pointCount() > 0;
  bool running = false;
  for (const auto& j : ctx.jobs) running |= j.title.rfind("filter ", 0) == 0;
  ImGui::BeginDisabled(!canRun || running);
  if (ImGui::Button("Run", ImVec2(-1, 0))) ctx.commands.runFilter(picked);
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
  if (e) parameterForm(*e);
}

}  // namespace ghostlab::ui
