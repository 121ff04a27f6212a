#pragma once
// Every keyboard shortcut and mouse gesture of the window, in one table: the window acts on
// it and the Help panel lists it, so they cannot disagree. Views follow CloudCompare's keys
// (8 top, 5 front, 6 side, 7 iso; left drag rotates, right drag pans, wheel zooms).
#include <string>
#include <vector>

namespace ghostlab::ui {

enum class Action {
  ViewTop, ViewFront, ViewSide, ViewIso, ViewNextRobot, ResetView, Focus,
  PlayPause, StepBack, StepForward, PointSizeUp, PointSizeDown, NextColourMode,
  ToggleDataPanel, ToggleRightPanel, ToggleLog, ToggleHelp, ToggleFileBrowser,
  Screenshot, Quit,
};

struct Shortcut {
  Action action;
  int key;    // input::k* code
  int mods;   // required modifiers (input::kCtrl ...)
  std::string keys;         // as shown: "Ctrl+O"
  std::string description;
};

const std::vector<Shortcut>& shortcuts();

/// Mouse gestures (not actions: the view controller handles them), for the Help panel.
struct Gesture {
  std::string input, description;
};
const std::vector<Gesture>& gestures();

}  // namespace ghostlab::ui
