#include "ui/tools/LabelingShortcuts.h"

#include "ui/state/InputEvent.h"
#include "ui/tools/LabelingTools.h"

namespace ghostlab::ui {

namespace {
/// The input code of a class key ("0".."9", "a".."z", "backspace") and how Help shows it.
std::pair<int, std::string> inputOfKey(const std::string& key) {
  if (key == "backspace") return {input::kBackspace, "Backspace"};
  const char c = key[0];
  if (c >= '0' && c <= '9') return {input::k0 + (c - '0'), std::string(1, c)};
  return {input::letter(c), std::string(1, char(c - 'a' + 'A'))};
}
}  // namespace

const std::vector<LabelShortcut>& labelShortcuts() {
  static const std::vector<LabelShortcut> table = labelShortcuts(LabelClasses::builtIn());
  return table;
}

std::vector<LabelShortcut> labelShortcuts(const LabelClasses& classes) {
  using namespace input;
  {
    std::vector<LabelShortcut> t{
        {LabelAction::Undo, letter('z'), kCtrl, -1, "Ctrl+Z", "Undo the last label edit"},
        {LabelAction::Redo, letter('y'), kCtrl, -1, "Ctrl+Y", "Redo"},
        {LabelAction::Redo, letter('z'), kCtrl | kShift, -1, "Ctrl+Shift+Z", "Redo"},
        {LabelAction::Save, letter('s'), kCtrl, -1, "Ctrl+S", "Save the hand labels (in a review: the merged file and its progress)"},
        {LabelAction::ToolOrbit, kEscape, 0, -1, "Esc", "Orbit tool (cancels a selection gesture)"},
        {LabelAction::ToolRectangle, letter('s'), 0, -1, "S", "Rectangle selection"},
        {LabelAction::ToolLasso, letter('l'), 0, -1, "L", "Lasso selection"},
        {LabelAction::ToolBrush, letter('b'), 0, -1, "B", "Brush selection (wheel: radius)"},
        {LabelAction::ToolBox, letter('x'), 0, -1, "X", "3-D box selection (drag its footprint)"},
        {LabelAction::InvertSelection, letter('i'), 0, -1, "I", "Invert the selection"},
        {LabelAction::ClearSelection, kDelete, 0, -1, "Delete", "Clear the selection"},
        {LabelAction::GrowSelection, letter('g'), 0, -1, "G", "Grow the selection to connected points"},
        {LabelAction::ToggleHideLabeled, letter('h'), 0, -1, "H", "Hide / show labeled points"},
        {LabelAction::LabelsTab, kF6, 0, -1, "F6", "The Labels tab"},
        {LabelAction::ReviewNext, letter('n'), 0, -1, "N", "Review: the next cluster of disputed points"},
        {LabelAction::ReviewPrevious, letter('n'), kShift, -1, "Shift+N", "Review: the previous cluster"},
        {LabelAction::ReviewTakeSource, k1, 0, 0, "1", "Review: the cluster takes A's labels"},
        {LabelAction::ReviewTakeSource, k2, 0, 1, "2", "Review: the cluster takes B's labels"},
        {LabelAction::ReviewTakeSource, k3, 0, 2, "3", "Review: the cluster takes C's labels (three labelers or more)"},
        {LabelAction::ReviewTakeSource, k4, 0, 3, "4", "Review: the cluster takes D's labels"},
        {LabelAction::ReviewToggleShown, letter('t'), 0, -1, "T", "Review: show the labels under review, A's, B's, ... in turn"},
    };
    for (const LabelClassDef& c : classes.classes()) {
      if (c.key.empty()) continue;
      const auto [code, shown] = inputOfKey(c.key);
      if (c.role != ClassRole::Ghost) {
        t.push_back({LabelAction::AssignClass, code, kCtrl, -1, "Ctrl+" + shown,
                     "Label the selection " + c.name + " (in a review, nothing selected: the cluster)", c.code});
        continue;
      }
      for (int r = 0; c.key[0] + r <= '9'; ++r)
        t.push_back({LabelAction::AssignGhost, code + r, kCtrl, r, "Ctrl+" + std::to_string(c.key[0] - '0' + r),
                     "Label the selection (in a review: the cluster) " + classes.nameOf(label::ghostOf(r)), label::ghostOf(r)});
    }
    return t;
  }
}

const std::vector<std::pair<std::string, std::string>>& labelGestures() {
  static const std::vector<std::pair<std::string, std::string>> table{
      {"Left drag (a selection tool)", "Select: rectangle, lasso path, brush strokes, box footprint"},
      {"Shift + left drag", "Add to the selection (this gesture)"},
      {"Ctrl + left drag", "Subtract from the selection (this gesture)"},
      {"Wheel (brush tool)", "Brush radius"},
  };
  return table;
}

bool runLabelShortcut(int key, int mods, LabelingTools& tools, AppState& state) {
  const int relevant = mods & (input::kCtrl | input::kShift | input::kAlt);
  const bool reviewing = tools.review() != nullptr;
  const bool toCluster = reviewing && tools.selection().empty();  // class keys label the cluster
  for (const auto& s : labelShortcuts(tools.classes())) {
    if (s.key != key || s.mods != relevant) continue;
    const bool reviewKey = s.action == LabelAction::ReviewNext || s.action == LabelAction::ReviewPrevious ||
                           s.action == LabelAction::ReviewTakeSource || s.action == LabelAction::ReviewToggleShown;
    if (reviewKey && !reviewing) return false;
    switch (s.action) {
      case LabelAction::Undo: tools.undo(); break;
      case LabelAction::Redo: tools.redo(); break;
      case LabelAction::Save: tools.save(); break;
      case LabelAction::ToolOrbit: state.tools.tool = "orbit"; break;
      case LabelAction::ToolRectangle: state.tools.tool = "rectangle"; break;
      case LabelAction::ToolLasso: state.tools.tool = "lasso"; break;
      case LabelAction::ToolBrush: state.tools.tool = "brush"; break;
      case LabelAction::ToolBox: state.tools.tool = "box"; break;
      case LabelAction::InvertSelection: tools.invertSelection(state); break;
      case LabelAction::ClearSelection: tools.clearSelection(state); break;
      case LabelAction::GrowSelection: tools.growSelection(state.tools.growRadius, state); break;
      case LabelAction::AssignClass:
        if (toCluster) tools.reviewTakeClass(s.code);
        else tools.assign(s.code);
        break;
      case LabelAction::AssignGhost:
        if (std::size_t(s.robot) >= tools.robotCount()) break;
        if (toCluster) tools.reviewTakeClass(label::ghostOf(s.robot));
        else tools.assign(label::ghostOf(s.robot));
        break;
      case LabelAction::ReviewNext: tools.reviewStep(1); break;
      case LabelAction::ReviewPrevious: tools.reviewStep(-1); break;
      case LabelAction::ReviewTakeSource: tools.reviewTakeSource(std::size_t(s.robot)); break;
      case LabelAction::ReviewToggleShown: tools.reviewToggleShown(); break;
      case LabelAction::ToggleHideLabeled: {
        labels::ViewFilter f = tools.viewFilter();
        f.hideLabeled = !f.hideLabeled;
        tools.setViewFilter(f);
        break;
      }
      case LabelAction::LabelsTab:
        state.panels.right = true;
        state.rightTab = RightTab::Labels;
        break;
    }
    return true;
  }
  return false;
}

}  // namespace ghostlab::ui
