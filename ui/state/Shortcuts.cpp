#include "ui/state/Shortcuts.h"

#include "ui/state/InputEvent.h"

namespace ghostlab::ui {

const std::vector<Shortcut>& shortcuts() {
  using namespace input;
  static const std::vector<Shortcut> table{
      {Action::ViewTop, k8, 0, "8", "Top view (looking down)"},
      {Action::ViewFront, k5, 0, "5", "Front view"},
      {Action::ViewSide, k6, 0, "6", "Side view"},
      {Action::ViewIso, k7, 0, "7", "Isometric view"},
      {Action::ViewNextRobot, letter('v'), 0, "V", "View from the next robot's sensor; it rides along with the timeline until the camera is moved"},
      {Action::ResetView, letter('r'), 0, "R", "Reset the camera"},
      {Action::Focus, letter('f'), 0, "F", "Focus on the selection (the whole cloud when none)"},
      {Action::PlayPause, kSpace, 0, "Space", "Play / pause the log"},
      {Action::StepBack, kLeftArrow, 0, "Left", "Timeline: one second back"},
      {Action::StepForward, kRightArrow, 0, "Right", "Timeline: one second forward"},
      {Action::PointSizeUp, kEqual, 0, "+ (=)", "Bigger points"},
      {Action::PointSizeDown, kMinus, 0, "-", "Smaller points"},
      {Action::NextColourMode, letter('c'), 0, "C", "Next colour mode"},
      {Action::ToggleDataPanel, kF7, 0, "F7", "Show / hide the Data panel"},
      {Action::ToggleRightPanel, kF8, 0, "F8", "Show / hide the Filters/Metrics panel"},
      {Action::ToggleLog, kF9, 0, "F9", "Expand / collapse the Log"},
      {Action::ToggleHelp, kF1, 0, "F1", "This help"},
      {Action::ToggleFileBrowser, letter('o'), kCtrl, "Ctrl+O", "Open a file (file browser with recent files)"},
      {Action::Screenshot, kF12, 0, "F12", "Save a screenshot (PNG, current directory)"},
      {Action::Quit, letter('q'), kCtrl, "Ctrl+Q", "Quit"},
  };
  return table;
}

const std::vector<Gesture>& gestures() {
  static const std::vector<Gesture> table{
      {"Left drag", "Rotate about the focal point"},
      {"Right drag / middle drag", "Pan"},
      {"Wheel", "Zoom (dolly towards the focal point)"},
      {"Ctrl + wheel", "Point size"},
      {"Drop files on the window", "Open them (session folder, benchmark folder, PCD, PLY)"},
      {"Drag a side panel's inner edge", "Resize the panel (double-click: its default width)"},
  };
  return table;
}

}  // namespace ghostlab::ui
