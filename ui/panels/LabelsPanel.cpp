// Labels tab: the hand-labeling controls. Tool and mode, the selection (invert, clear,
// grow, a 3-D box), assigning a class (ghost of robot N, static, unknown), undo / redo with
// the history's size, what the labeling view shows (hide labeled, one class, one robot or
// frame), pre-labels from the last filter (proposed apart from confirmed), class counts,
// and the label files (save, import, export).
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "core/labels/LabelAssignment.h"
#include "ui/panels/PanelWindow.h"
#include "ui/panels/Panels.h"
#include "ui/tools/LabelingShortcuts.h"
#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

namespace {
void toolRow(AppState& s) {
  // Radio buttons that wrap to the next line when the panel is narrow.
  auto wrap = [](const char* next) {
    const ImGuiStyle& st = ImGui::GetStyle();
    const float w = ImGui::CalcTextSize(next).x + ImGui::GetFrameHeight() + st.ItemInnerSpacing.x;
    const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
    if (ImGui::GetItemRectMax().x + st.ItemSpacing.x + w <= right) ImGui::SameLine();
  };
  bool first = true;
  for (ViewTool t : {ViewTool::Orbit, ViewTool::Rectangle, ViewTool::Lasso, ViewTool::Brush, ViewTool::Box}) {
    if (!first) wrap(toString(t));
    first = false;
    if (ImGui::RadioButton(toString(t), s.tools.tool == toString(t))) s.tools.tool = toString(t);
  }
  first = true;
  for (auto m : {select::SelectMode::Replace, select::SelectMode::Add, select::SelectMode::Subtract}) {
    if (!first) wrap(toString(m));
    first = false;
    if (ImGui::RadioButton(toString(m), s.tools.mode == toString(m))) s.tools.mode = toString(m);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("For one gesture: Shift adds, Ctrl subtracts");
  }
  ImGui::Checkbox("Visible points only", &s.tools.visibleOnly);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Depth-tested: points hidden behind nearer ones are not selected (else through the cloud)");
  ImGui::SliderFloat("Brush radius", &s.tools.brushRadius, 1, 400, "%.0f px", ImGuiSliderFlags_Logarithmic);
}

void selectionSection(PanelContext& ctx, LabelingTools& lt) {
  AppState& s = ctx.state;
  ImGui::Text("Selected: %zu points", lt.selection().count());
  if (ImGui::Button("Invert")) lt.invertSelection(s);
  ImGui::SameLine();
  if (ImGui::Button("Clear")) lt.clearSelection(s);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("##grow", &s.tools.growRadius, 0.005f, 0.005f, 2.0f, "%.3f m");
  ImGui::SameLine();
  if (ImGui::Button("Grow")) lt.growSelection(s.tools.growRadius, s);
  if (ImGui::TreeNode("3-D box")) {
    // The session's own fields: a box selected sets them, the user edits them in between
    // (refilled from the last box every frame, an edit was undone at once).
    Eigen::AlignedBox3f& box = lt.boxFields();
    ImGui::DragFloat3("min", box.min().data(), 0.01f);
    ImGui::DragFloat3("max", box.max().data(), 0.01f);
    if (ImGui::Button("Select in box")) {
      select::SelectMode mode = select::SelectMode::Replace;
      parseSelectMode(s.tools.mode, mode);
      lt.selectInBox(Eigen::AlignedBox3f(box), mode, s);
    }
    ImGui::TextDisabled("or drag its footprint with the box tool");
    ImGui::TreePop();
  }
}

/// The key that assigns `code` ("Ctrl+0"), or empty.
std::string keyOf(const std::vector<LabelShortcut>& keys, LabelCode code) {
  for (const auto& k : keys)
    if ((k.action == LabelAction::AssignClass || k.action == LabelAction::AssignGhost) && k.code == code) return k.keys;
  return {};
}

void assignSection(PanelContext& ctx, LabelingTools& lt) {
  const bool none = lt.selection().empty();
  const LabelClasses& classes = ctx.session->classes();
  const std::vector<LabelShortcut> keys = labelShortcuts(classes);
  std::string ghostName = classes.ofRole(ClassRole::Ghost).name;
  if (!ghostName.empty()) ghostName[0] = char(std::toupper(static_cast<unsigned char>(ghostName[0])));
  ImGui::BeginDisabled(none);
  auto button = [&](LabelCode code, Rgb8 colour, const std::string& text) {
    ImGui::PushID(code);
    ImGui::ColorButton("##c", toImColour(colour), ImGuiColorEditFlags_NoTooltip, ImVec2(14, 14));
    ImGui::SameLine();
    if (ImGui::Button(text.c_str())) lt.assign(code);
    const std::string key = keyOf(keys, code);
    if (!key.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", key.c_str());
    ImGui::PopID();
  };
  for (const auto& r : ctx.session->robots)
    button(label::ghostOf(r.id), r.displayColour, ghostName + " of " + r.name + " (robot " + std::to_string(r.id) + ")");
  for (ClassRole role : {ClassRole::Static, ClassRole::Unknown}) {
    const LabelClassDef& c = classes.ofRole(role);
    button(c.code, c.colour.value_or(Rgb8{}), c.name);
  }
  for (const LabelClassDef* c : classes.others()) button(c->code, c->colour.value_or(Rgb8{}), c->name);
  ImGui::EndDisabled();
  const auto& h = lt.labeling().history();
  ImGui::BeginDisabled(!h.canUndo());
  if (ImGui::Button("Undo")) lt.undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!h.canRedo());
  if (ImGui::Button("Redo")) lt.redo();
  ImGui::EndDisabled();
  ImGui::TextDisabled("history: %zu undo, %zu redo, %.1f KiB of %.0f MiB", h.undoCount(), h.redoCount(),
                      double(h.memoryBytes()) / 1024.0, double(h.budget()) / 1048576.0);
  if (h.canUndo()) ImGui::TextDisabled("undo: %s", h.undoDescription().c_str());
}

void viewSection(PanelContext& ctx, LabelingTools& lt) {
  labels::ViewFilter f = lt.viewFilter();
  bool changed = ImGui::Checkbox("Hide labeled points", &f.hideLabeled);
  std::string cls = "any class";
  if (f.onlyClass.kind == labels::LabelClass::Kind::Unknown) cls = "unknown";
  if (f.onlyClass.kind == labels::LabelClass::Kind::Static) cls = "static";
  if (f.onlyClass.kind == labels::LabelClass::Kind::Ghost) cls = "ghosts";
  if (f.onlyClass.kind == labels::LabelClass::Kind::GhostOfRobot) cls = labels::labelName(label::ghostOf(f.onlyClass.robot));
  if (ImGui::BeginCombo("Show only", cls.c_str())) {
    using K = labels::LabelClass::Kind;
    auto item = [&](const char* name, labels::LabelClass c) {
      if (ImGui::Selectable(name, cls == name)) {
        f.onlyClass = c;
        changed = true;
      }
    };
    item("any class", {K::Any, -1});
    item("unknown", {K::Unknown, -1});
    item("static", {K::Static, -1});
    item("ghosts", {K::Ghost, -1});
    for (const auto& r : ctx.session->robots) item(labels::labelName(label::ghostOf(r.id)).c_str(), labels::LabelClass::ghostOf(r.id));
    ImGui::EndCombo();
  }
  const std::string robot = f.robot ? ctx.session->robots[std::size_t(*f.robot)].name : "all robots";
  if (ImGui::BeginCombo("Isolate robot", robot.c_str())) {
    if (ImGui::Selectable("all robots", !f.robot)) f.robot.reset(), changed = true;
    for (const auto& r : ctx.session->robots)
      if (ImGui::Selectable(r.name.c_str(), f.robot && *f.robot == r.id)) f.robot = r.id, changed = true;
    ImGui::EndCombo();
  }
  bool oneFrame = f.frame.has_value();
  if (ImGui::Checkbox("Isolate frame", &oneFrame)) {
    f.frame = oneFrame ? std::optional<std::size_t>(0) : std::nullopt;
    changed = true;
  }
  if (f.frame && !ctx.session->frames().empty()) {
    int fr = int(*f.frame);
    ImGui::SameLine();
    ImGui::SetNextItemWidth(120);
    if (ImGui::InputInt("##frame", &fr)) {
      f.frame = std::size_t(std::clamp(fr, 0, int(ctx.session->frames().size()) - 1));
      changed = true;
    }
    const auto& meta = ctx.session->frames()[*f.frame].meta;
    ImGui::SameLine();
    ImGui::TextDisabled("robot %d, t %.2f s", meta.robot, meta.stamp);
  }
  if (changed) lt.setViewFilter(f);
}

void proposalSection(PanelContext& ctx, LabelingTools& lt) {
  ImGui::BeginDisabled(!ctx.lastFilterMask);
  if (ImGui::Button("Pre-label from the last filter")) {
    lt.propose(*ctx.lastFilterMask);
    ctx.state.colourMode = "labels";
    ctx.commands.stateChanged();
  }
  ImGui::EndDisabled();
  if (!ctx.lastFilterMask) ImGui::TextDisabled("(run a filter first)");
  if (!lt.labeling().hasProposals()) return;
  ImGui::Text("Proposed (not confirmed): %zu ghosts, %zu static", lt.proposedGhosts(), lt.proposedStatic());
  ImGui::TextDisabled("shown lighter than confirmed labels in the \"labels\" colours");
  if (ImGui::Button("Confirm all")) lt.confirmProposals(false);
  ImGui::SameLine();
  ImGui::BeginDisabled(lt.selection().empty());
  if (ImGui::Button("Confirm at selection")) lt.confirmProposals(true);
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Drop proposals")) lt.clearProposals();
}

void countsSection(PanelContext& ctx) {
  if (!ctx.handCounts) {
    ImGui::TextDisabled("No hand labels yet.");
    return;
  }
  const LabelCounts& c = *ctx.handCounts;
  const LabelClasses& classes = ctx.session->classes();
  ImGui::Text("%s %zu | %s %zu | %s %zu", classes.ofRole(ClassRole::Unknown).name.c_str(), c.unknown,
              classes.ofRole(ClassRole::Static).name.c_str(), c.staticPts, classes.ofRole(ClassRole::Ghost).name.c_str(),
              c.ghosts);
  for (std::size_t r = 0; r < c.ghostsOfRobot.size(); ++r)
    ImGui::Text("  %s: %zu", classes.nameOf(label::ghostOf(int(r))).c_str(), c.ghostsOfRobot[r]);
  for (const LabelClassDef* o : classes.others()) {
    const std::size_t k = std::size_t(o->code - label::kOtherBase);
    ImGui::Text("%s %zu", o->name.c_str(), k < c.ofOther.size() ? c.ofOther[k] : 0);
  }
}

void filesSection(LabelingTools& lt) {
  if (lt.paths().saved.empty()) ImGui::TextWrapped("A simulated team: export its labels to keep them.");
  else ImGui::TextWrapped("Labels file: %s (%s)", lt.paths().saved.string().c_str(),
                          lt.modified() ? "unsaved changes" : "all saved");
  if (ImGui::Button("Save labels (Ctrl+S)")) lt.save();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputText("##path", &lt.exchangePath());  // each session's own (it was one for all)
  if (ImGui::Button("Import")) lt.importLabels(lt.exchangePath());
  ImGui::SameLine();
  if (ImGui::Button("Export")) lt.exportLabels(lt.exchangePath());
  ImGui::TextDisabled(".label (SemanticKITTI) or .pcd (label field)");
}
/// `flags` for a fixed-fit table of columns `widths` wide (their widest texts) and `rows`
/// rows that fits the panel's width; one wider scrolls sideways (ScrollX: a child window,
/// `size` its height: the rows and the scroll bar). The caller freezes the first column.
ImGuiTableFlags fittingTable(const std::vector<float>& widths, int rows, ImVec2& size, ImGuiTableFlags flags) {
  const ImGuiStyle& st = ImGui::GetStyle();
  float width = 1;
  for (float w : widths) width += w + 2 * st.CellPadding.x + 1;  // padding both sides and a border line
  size = ImVec2(0, 0);
  if (width <= ImGui::GetContentRegionAvail().x) return flags;
  size.y = float(rows) * (ImGui::GetTextLineHeight() + 2 * st.CellPadding.y + 1) + st.ScrollbarSize + 2;
  return flags | ImGuiTableFlags_ScrollX;
}
/// The confusion matrix (rows A, columns B). Its columns are headed by number ("1" is the
/// first row's class; the full name in a tooltip), so the counts fit the panel's width; a
/// matrix still wider than the panel (many classes, long names) scrolls sideways with its
/// first column (A's class) frozen. Every count's tooltip names both classes.
void confusionTable(const LabelClasses& classes, const labels::PairAgreement& p) {
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("confusion: rows A, columns B (hover for the classes)");
  ImGui::PopTextWrapPos();
  const std::size_t n = p.classes.size();
  const int cols = int(n) + 1;
  if (cols > 64) return;  // ImGui's column limit; never reached with label::kMaxRobots + the other classes
  // Each column as wide as its widest text (fixed-fit sizing).
  std::vector<std::string> rowNames(n);
  std::vector<float> widths(n + 1, ImGui::CalcTextSize("A \\ B").x);
  for (std::size_t c = 0; c < n; ++c) widths[c + 1] = ImGui::CalcTextSize(std::to_string(c + 1).c_str()).x;
  for (std::size_t r = 0; r < n; ++r) {
    rowNames[r] = std::to_string(r + 1) + " " + classes.nameOf(p.classes[r]);
    widths[0] = std::max(widths[0], ImGui::CalcTextSize(rowNames[r].c_str()).x);
    for (std::size_t c = 0; c < n && c < p.confusion[r].size(); ++c)
      widths[c + 1] = std::max(widths[c + 1], ImGui::CalcTextSize(std::to_string(p.confusion[r][c]).c_str()).x);
  }
  ImVec2 size;
  const ImGuiTableFlags flags = fittingTable(widths, cols, size, ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit);
  if (!ImGui::BeginTable("confusion", cols, flags, size)) return;
  if (flags & ImGuiTableFlags_ScrollX) ImGui::TableSetupScrollFreeze(1, 0);
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextDisabled("A \\ B");
  for (std::size_t c = 0; c < n; ++c) {
    ImGui::TableNextColumn();
    ImGui::Text("%zu", c + 1);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("B: %s", classes.nameOf(p.classes[c]).c_str());
  }
  for (std::size_t r = 0; r < n; ++r) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(rowNames[r].c_str());
    for (std::size_t c = 0; c < n && c < p.confusion[r].size(); ++c) {
      ImGui::TableNextColumn();
      ImGui::Text("%llu", static_cast<unsigned long long>(p.confusion[r][c]));
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("A: %s, B: %s", classes.nameOf(p.classes[r]).c_str(), classes.nameOf(p.classes[c]).c_str());
    }
  }
  ImGui::EndTable();
}
void agreementSection(PanelContext& ctx, LabelingTools& lt) {
  const LabelClasses& classes = ctx.session->classes();
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("##compare", &lt.comparePath());
  ImGui::SameLine();
  if (ImGui::Button("Compare")) lt.compareWith(lt.comparePath());
  // Wrapped at the panel's edge: the right panel is narrow and these lines are long.
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("the hand labels (A) against another labeler's .label / .pcd (B)");
  const auto& a = lt.agreement();
  if (!a) {
    ImGui::PopTextWrapPos();
    return;
  }
  const labels::PairAgreement& p = a->pair;
  if (!lt.agreementCurrent())
    ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "the hand labels have changed since: Compare again for current figures");
  ImGui::Text("Cohen's kappa %.4f, %.2f %% agree, %zu points differ", p.kappa,
              p.points ? 100.0 * double(p.agreed) / double(p.points) : 100.0, a->disputed);
  if (a->handTruth && a->otherTruth)
    ImGui::Text("against the truth: A kappa %.4f, B kappa %.4f", a->handTruth->kappa, a->otherTruth->kappa);
  ImGui::PopTextWrapPos();
  // Per class IoU and counts; scrolled sideways with the class column frozen when wider than the panel.
  std::vector<float> widths = {ImGui::CalcTextSize("class").x, ImGui::CalcTextSize("0.000").x, 0, 0};
  for (const labels::ClassIou& c : p.iou) {
    widths[0] = std::max(widths[0], ImGui::CalcTextSize(classes.nameOf(c.code).c_str()).x);
    widths[2] = std::max(widths[2], ImGui::CalcTextSize(std::to_string(c.inA).c_str()).x);
    widths[3] = std::max(widths[3], ImGui::CalcTextSize(std::to_string(c.inB).c_str()).x);
  }
  ImVec2 size;
  const ImGuiTableFlags flags = fittingTable(widths, int(p.iou.size()) + 1, size,
                                             ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit);
  if (ImGui::BeginTable("iou", 4, flags, size)) {
    if (flags & ImGuiTableFlags_ScrollX) ImGui::TableSetupScrollFreeze(1, 0);
    for (const char* h : {"class", "IoU", "A", "B"}) ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    for (const labels::ClassIou& c : p.iou) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(classes.nameOf(c.code).c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", c.iou);
      ImGui::TableNextColumn();
      ImGui::Text("%llu", static_cast<unsigned long long>(c.inA));
      ImGui::TableNextColumn();
      ImGui::Text("%llu", static_cast<unsigned long long>(c.inB));
    }
    ImGui::EndTable();
  }
  confusionTable(classes, p);
}
void reviewSection(PanelContext& ctx, LabelingTools& lt) {
  if (const labels::LabelReview* r = lt.review()) {
    ImGui::TextWrapped("Reviewing %s", lt.reviewFile().string().c_str());
    ImGui::PushTextWrapPos(0.0f);  // the progress and hint lines are longer than the panel is wide
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "%s", lt.reviewProgress().c_str());
    ImGui::PopTextWrapPos();
    ImGui::Text("%zu disputed points, %zu settled", r->disputedCount(), r->settledCount());
    ImGui::TextDisabled("clusters: disputed points within %.3f m", double(r->radius()));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("the radius this review was started with, kept in its file:\n"
                        "a resumed review makes the same clusters");
    if (!r->clusters().empty())
      ImGui::TextDisabled("this cluster: %zu points%s", r->clusters()[r->current()].members.size(),
                          r->clusterSettled(r->current()) ? ", settled" : "");
    if (ImGui::Button("< Previous")) lt.reviewStep(-1);
    ImGui::SameLine();
    if (ImGui::Button("Next >")) lt.reviewStep(1);
    ImGui::SameLine();
    ImGui::TextDisabled("Shift+N / N");
    for (std::size_t s = 0; s < r->sourceCount(); ++s) {
      const std::string name = std::string(1, char('A' + std::min<std::size_t>(s, 25)));
      const std::string text = "Take " + name + " (" + std::to_string(s + 1) + ")";
      if (s > 0) ImGui::SameLine();
      if (ImGui::Button(text.c_str())) lt.reviewTakeSource(s);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", r->state().sources[s].c_str());
    }
    const int shown = lt.reviewShown();
    const std::string who = shown < 0 ? std::string("under review") : std::string(1, char('A' + shown));
    if (ImGui::Button(("Showing: " + who + " (T)").c_str())) lt.reviewToggleShown();
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("another class: its Ctrl key with nothing selected");
    ImGui::PopTextWrapPos();
    if (ImGui::Button("Save review (Ctrl+S)")) lt.save();
    ImGui::SameLine();
    if (ImGui::Button("Close review")) lt.closeReview();
    return;
  }
  ImGui::TextDisabled("a merged file (labels merge --policy review)");
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("##review", &lt.reviewPath());
  ImGui::SameLine();
  if (ImGui::Button("Open##review")) lt.openReview(lt.reviewPath());
  ImGui::TextDisabled("or two labelers' files, merged into the file above");
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("A##review", &lt.reviewPathA());
  ImGui::SetNextItemWidth(-70);
  ImGui::InputText("B##review", &lt.reviewPathB());
  if (ImGui::Button("Review A against B")) lt.openReview(lt.reviewPathA(), lt.reviewPathB(), lt.reviewPath());
  ImGui::SetNextItemWidth(90);
  ImGui::DragFloat("cluster radius", &lt.reviewRadius(), 0.005f, 0.005f, 2.0f, "%.3f m");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("disputed points closer than this are one cluster");
  if (lt.review()) {
    ctx.state.colourMode = "labels";
    ctx.commands.stateChanged();
  }
}
}  // namespace

void drawLabelsTab(PanelContext& ctx) {
  if (!ctx.session || !ctx.labeling) {
    ImGui::TextWrapped("Open a session to label it.");
    return;
  }
  LabelingTools& lt = *ctx.labeling;
  if (ImGui::CollapsingHeader("Tool", ImGuiTreeNodeFlags_DefaultOpen)) toolRow(ctx.state);
  if (ImGui::CollapsingHeader("Selection", ImGuiTreeNodeFlags_DefaultOpen)) selectionSection(ctx, lt);
  if (ImGui::CollapsingHeader("Assign", ImGuiTreeNodeFlags_DefaultOpen)) assignSection(ctx, lt);
  if (ImGui::CollapsingHeader("Labeling view")) viewSection(ctx, lt);
  if (ImGui::CollapsingHeader("Pre-labeling")) proposalSection(ctx, lt);
  if (ImGui::CollapsingHeader("Counts", ImGuiTreeNodeFlags_DefaultOpen)) countsSection(ctx);
  if (ImGui::CollapsingHeader("Files", ImGuiTreeNodeFlags_DefaultOpen)) filesSection(lt);
  if (ImGui::CollapsingHeader("Agreement", lt.agreement() ? ImGuiTreeNodeFlags_DefaultOpen : 0)) agreementSection(ctx, lt);
  if (ImGui::CollapsingHeader("Review", lt.review() ? ImGuiTreeNodeFlags_DefaultOpen : 0)) reviewSection(ctx, lt);
}

}  // namespace ghostlab::ui
