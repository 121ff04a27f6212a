#pragma once
// The labeling keys, one table that the window acts on and the Help panel lists. Undo, redo
// and save follow the usual habits (Ctrl+Z, Ctrl+Y / Ctrl+Shift+Z, Ctrl+S); the tools take
// single letters as in point_labeler and CloudCompare's segmentation (Esc back to orbit,
// I inverts), and Ctrl+1..9 give the selection the ghost class of robot 0..8.
#include <string>
#include <utility>
#include <vector>

#include "ui/state/AppState.h"

namespace ghostlab::ui {

class LabelingTools;

enum class LabelAction {
  Undo, Redo, Save, ToolOrbit, ToolRectangle, ToolLasso, ToolBrush, ToolBox,
  InvertSelection, ClearSelection, GrowSelection, AssignStatic, AssignUnknown, AssignGhost,
  ToggleHideLabeled, LabelsTab,
};

struct LabelShortcut {
  LabelAction action;
  int key;   // input::k* code
  int mods;  // exact modifiers among Ctrl, Shift and Alt
  int robot; // AssignGhost: the robot
  std::string keys, description;
};

const std::vector<LabelShortcut>& labelShortcuts();

/// The selection tools' mouse gestures, for the Help panel: {input, description}.
const std::vector<std::pair<std::string, std::string>>& labelGestures();

/// Runs the shortcut for `key` with modifiers `mods` (input::k* bits), if there is one.
/// True when a shortcut ran.
bool runLabelShortcut(int key, int mods, LabelingTools& tools, AppState& state);

}  // namespace ghostlab::ui
