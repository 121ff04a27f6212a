// Left panel: the source, the robots (colour swatch, sensor, frames, points, pose error,
// visibility), sensors, and label classes with counts; for a benchmark-layout folder, the
// correction of which robot took which scans.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"

namespace ghostlab::ui {

namespace {
// Mean planar distance between estimated and true poses over a robot's frames (m), or -1.
double meanPoseError(const Session& s, int robot) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& f : s.frames())
    if (f.meta.robot == robot && f.meta.truth) {
      sum += f.meta.estimate.distanceTo(*f.meta.truth);
      ++n;
    }
  return n ? sum / double(n) : -1;
}

/// Where a class row's numbers end (window-local x): the percentages right-aligned at the
/// panel's right edge, the counts right-aligned before them. A class file may name classes
/// ("dynamic, not a robot") too long for the counts beside them in a narrow panel (they ran
/// into a fixed column at 120 px): such a row's numbers go under its name, in the same columns.
struct CountColumns {
  float countRight = 0, percentRight = 0;
};
CountColumns countColumns() {
  const float right = ImGui::GetCursorPosX() + ImGui::GetContentRegionAvail().x;
  const float gap = 2 * ImGui::GetStyle().ItemSpacing.x;
  return {right - ImGui::CalcTextSize("100.00 %").x - gap, right};
}
void labelRow(const char* name, bool* shown, std::size_t count, std::size_t total, const CountColumns& cols,
              PanelContext& ctx) {
  if (ImGui::Checkbox(name, shown)) ctx.commands.stateChanged();
  char n[32], pct[32];
  std::snprintf(n, sizeof n, "%zu", count);
  std::snprintf(pct, sizeof pct, "%.2f %%", total ? 100.0 * double(count) / double(total) : 0.0);
  const float countX = cols.countRight - ImGui::CalcTextSize(n).x;
  const float nameEnd = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetScrollX();
  if (nameEnd + ImGui::GetStyle().ItemSpacing.x <= countX) ImGui::SameLine(countX);
  else ImGui::SetCursorPosX(countX);  // (the checkbox ended the line: the numbers start the next)
  ImGui::TextUnformatted(n);
  ImGui::SameLine(cols.percentRight - ImGui::CalcTextSize(pct).x);
  ImGui::TextUnformatted(pct);
}
// A benchmark-layout folder names no robots: its scans were given to robots by pose
// continuity (or robot_ids.txt). The user corrects that here: robot A's scans in a range go
// to robot B (or a new robot), saved as robot_ids.txt beside pcd/ and the folder reopened.
void robotCorrection(PanelContext& ctx, const Session& ses) {
  if (!ImGui::CollapsingHeader("Robots of the scans")) return;
  AppState::RobotFix& fix = ctx.state.robotFix;
  const int robots = int(ses.robots.size());
  const int scans = int(ses.frames().size());
  fix.from = std::clamp(fix.from, 0, robots - 1);
  fix.to = std::clamp(fix.to, 0, robots);
  if (fix.last < 0 || fix.last >= scans) fix.last = scans - 1;
  fix.first = std::clamp(fix.first, 0, std::max(0, scans - 1));
  auto robotName = [&](int r) { return r < robots ? ses.robots[std::size_t(r)].name : std::string("a new robot"); };
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Give some scans of one robot to another; saved as robot_ids.txt beside pcd/, then reopened.");
  ImGui::PopStyleColor();
  ImGui::SetNextItemWidth(120);
  if (ImGui::BeginCombo("scans of", robotName(fix.from).c_str())) {
    for (int r = 0; r < robots; ++r)
      if (ImGui::Selectable(robotName(r).c_str(), r == fix.from)) fix.from = r;
    ImGui::EndCombo();
  }
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("from scan", &fix.first);
  ImGui::SetNextItemWidth(120);
  ImGui::InputInt("to scan", &fix.last);
  ImGui::SetNextItemWidth(120);
  if (ImGui::BeginCombo("go to", robotName(fix.to).c_str())) {
    for (int r = 0; r <= robots; ++r)
      if (ImGui::Selectable(robotName(r).c_str(), r == fix.to)) fix.to = r;
    ImGui::EndCombo();
  }
  ImGui::BeginDisabled(fix.from == fix.to);
  if (ImGui::Button("Reassign and save robot_ids.txt"))
    ctx.commands.reassignScans(fix.from, std::size_t(std::max(0, fix.first)), std::size_t(std::max(0, fix.last)), fix.to);
  ImGui::EndDisabled();
}
}  // namespace

void drawDataPanel(PanelContext& ctx, const PanelRect& r) {
  if (!beginDocked("Data", r)) {
    ImGui::End();
    return;
  }
  AppState& s = ctx.state;
  const Session* ses = ctx.session;
  ImGui::TextDisabled("Source");
  ImGui::TextWrapped("%s", ctx.source.empty() ? "(nothing open)" : ctx.source.c_str());
  if (!ses) {
    const auto opening = std::find_if(ctx.jobs.begin(), ctx.jobs.end(), [&ctx](const JobView& j) {
      return ctx.openJob && j.id == ctx.openJob && j.status == JobStatus::Running;
    });
    if (opening != ctx.jobs.end())
      ImGui::TextWrapped("Opening %s: %.0f %% (Cancel beside its progress bar over the view).", ctx.opening.c_str(),
                         100.0 * opening->fraction);
    else
      ImGui::TextWrapped("No session open: File > Open, or drop a file on the window.");
    ImGui::End();
    return;
  }
  ImGui::Text("%zu points, %zu frames, %zu robots", ses->pointCount(), ses->frames().size(), ses->robots.size());
  if (ses->endTime() > ses->startTime()) ImGui::Text("%.1f s of log", ses->endTime() - ses->startTime());

  if (ImGui::CollapsingHeader("Robots", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (s.robotShown.size() != ses->robots.size()) s.robotShown.assign(ses->robots.size(), 1);
    std::vector<std::size_t> frames(ses->robots.size(), 0), points(ses->robots.size(), 0);
    for (const auto& f : ses->frames()) {
      ++frames[std::size_t(f.meta.robot)];
      points[std::size_t(f.meta.robot)] += f.count;
    }
    for (const auto& rb : ses->robots) {
      ImGui::PushID(rb.id);
      ImGui::ColorButton("##c", toImColour(rb.displayColour), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
      ImGui::SameLine();
      bool shown = s.robotShown[std::size_t(rb.id)] != 0;
      if (ImGui::Checkbox(rb.name.empty() ? "robot" : rb.name.c_str(), &shown)) {
        s.robotShown[std::size_t(rb.id)] = shown;
        ctx.commands.stateChanged();
      }
      ImGui::Indent(22);
      ImGui::TextDisabled("%s, %zu fr, %zu pts", toString(rb.sensor), frames[std::size_t(rb.id)],
                          points[std::size_t(rb.id)]);
      if (!rb.bodySource.empty()) {
        // Imported robots: which message the body came from ("URDF", "config", "default", ...).
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("body %.2f x %.2f x %.2f m (%s)", rb.body.size.x(), rb.body.size.y(),
                           rb.body.topOfMast() - rb.body.wheelClearance, rb.bodySource.c_str());
        ImGui::PopStyleColor();
        // Editable: the box the filters take for this robot (length, width, height, in m).
        float size[3] = {rb.body.size.x(), rb.body.size.y(), rb.body.size.z()};
        ImGui::SetNextItemWidth(-1);
        if (ImGui::DragFloat3("##body", size, 0.01f, 0.05f, 5.0f, "%.2f")) {
          RobotBody b = rb.body;
          b.size = Eigen::Vector3f(size[0], size[1], size[2]);
          ctx.commands.setRobotBody(rb.id, b);
        }
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("The body box (length, width, height, m) the filters take; drag or double-click to type");
      }
      const double err = meanPoseError(*ses, rb.id);
      if (err >= 0) ImGui::TextDisabled("pose error %.3f m (mean)", err);
      if (ctx.truthCounts && std::size_t(rb.id) < ctx.truthCounts->ghostsOfRobot.size())
        ImGui::TextDisabled("seen as ghost: %zu pts", ctx.truthCounts->ghostsOfRobot[std::size_t(rb.id)]);
      ImGui::Unindent(22);
      ImGui::PopID();
    }
  }
  if (ctx.robotIdsEditable && !ses->robots.empty()) robotCorrection(ctx, *ses);
  if (ImGui::CollapsingHeader("Sensors", ImGuiTreeNodeFlags_DefaultOpen)) {
    for (int k = 0; k < kSensorKindCount; ++k) {
      const auto kind = SensorKind(k);
      bool present = false;
      for (const auto& rb : ses->robots) present |= rb.sensor == kind;
      if (!present) continue;
      ImGui::ColorButton(toString(kind), toImColour(palette::sensorColour(kind)), ImGuiColorEditFlags_NoTooltip,
                         ImVec2(14, 14));
      ImGui::SameLine();
      bool shown = s.sensorShown[std::size_t(k)];
      if (ImGui::Checkbox(toString(kind), &shown)) {
        s.sensorShown[std::size_t(k)] = shown;
        ctx.commands.stateChanged();
      }
    }
  }
  if (ImGui::CollapsingHeader("Label classes", ImGuiTreeNodeFlags_DefaultOpen)) {
    const bool hasTruth = ses->hasTruth(), hasHand = ses->hasHandLabels();
    if (hasHand && hasTruth) {
      int which = s.labelsFromHand ? 1 : 0;
      bool changed = ImGui::RadioButton("truth", &which, 0);
      ImGui::SameLine();
      changed |= ImGui::RadioButton("hand labels", &which, 1);
      if (changed) {
        s.labelsFromHand = which == 1;
        ctx.commands.stateChanged();
      }
    } else {
      s.labelsFromHand = hasHand && !hasTruth;
    }
    const LabelCounts* c = s.labelsFromHand ? ctx.handCounts : ctx.truthCounts;
    const std::size_t total = ses->pointCount();
    if (c) {
      const LabelClasses& classes = ses->classes();
      const CountColumns column = countColumns();
      labelRow(classes.ofRole(ClassRole::Ghost).name.c_str(), &s.labelsShown.ghosts, c->ghosts, total, column, ctx);
      labelRow(classes.ofRole(ClassRole::Static).name.c_str(), &s.labelsShown.staticPts, c->staticPts, total, column, ctx);
      labelRow(classes.ofRole(ClassRole::Unknown).name.c_str(), &s.labelsShown.unknown, c->unknown, total, column, ctx);
      // The class file's further classes, each with its own toggle.
      for (const LabelClassDef* o : classes.others()) {
        const std::size_t k = std::size_t(o->code - label::kOtherBase);
        const std::size_t n = k < c->ofOther.size() ? c->ofOther[k] : 0;
        bool shown = s.labelsShown.otherShown(k);
        labelRow(o->name.c_str(), &shown, n, total, column, ctx);
        if (shown != s.labelsShown.otherShown(k)) s.labelsShown.showOther(k, shown);
      }
    } else {
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
      ImGui::TextWrapped("no labels in this session (all points unknown)");
      ImGui::PopStyleColor();
    }
  }
  ImGui::End();
}

}  // namespace ghostlab::ui
