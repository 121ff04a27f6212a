#pragma once
// The labeling keys, one table that the window acts on and the Help panel lists. Undo, redo
// and save follow the usual habits (Ctrl+Z, Ctrl+Y / Ctrl+Shift+Z, Ctrl+S); the tools take
// single letters as in point_labeler and CloudCompare's segmentation (Esc back to orbit,
// I inverts), and the class file's keys, pressed with Ctrl, give the selection a class
// (built in: Ctrl+0 static, Ctrl+Backspace unknown, Ctrl+1..9 ghost of robot 0..8, Ctrl+D
// dynamic, not a robot, Ctrl+N sensor noise). While a review is open: N / Shift+N the next /
// previous cluster, 1 takes A's labels, 2 B's (3, 4: C's, D's), T toggles which labels the
// disputed points show, and a class key with nothing selected gives the cluster that class.
#include <string>
#include <utility>
#include <vector>

#include "core/model/LabelClasses.h"
#include "ui/state/AppState.h"

namespace ghostlab::ui {

class LabelingTools;

enum class LabelAction {
  Undo, Redo, Save, ToolOrbit, ToolRectangle, ToolLasso, ToolBrush, ToolBox,
  InvertSelection, ClearSelection, GrowSelection, AssignClass, AssignGhost,
  ToggleHideLabeled, LabelsTab,
  // The review mode's (only while a review is open; Labels tab > Review):
  ReviewNext, ReviewPrevious, ReviewTakeSource, ReviewToggleShown,
};

struct LabelShortcut {
  LabelAction action;
  int key;   // input::k* code
  int mods;  // exact modifiers among Ctrl, Shift and Alt
  int robot; // AssignGhost: the robot; ReviewTakeSource: the labeler (0 = A)
  std::string keys, description;
  LabelCode code = label::kUnknown;  // AssignClass: the class
};

/// The keys with the classes of `classes`.
std::vector<LabelShortcut> labelShortcuts(const LabelClasses& classes);
/// The keys with the built-in classes.
const std::vector<LabelShortcut>& labelShortcuts();

/// The selection tools' mouse gestures, for the Help panel: {input, description}.
const std::vector<std::pair<std::string, std::string>>& labelGestures();

/// Runs the shortcut for `key` with modifiers `mods` (input::k* bits), if there is one, with
/// the classes of the tools' session. True when a shortcut ran.
bool runLabelShortcut(int key, int mods, LabelingTools& tools, AppState& state);

}  // namespace ghostlab::ui
