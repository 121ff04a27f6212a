#pragma once
#include <algorithm>
// What the user has set up in the window, as plain data: which panels are open, the colour
// mode, point size, what is shown, the time on the timeline, the camera, the selection.
// The window edits it; `ghostlab render --ui --ui-state FILE` and recordings start from it
// (JSON via toJson/fromJson), so a UI render is reproducible from a file.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/model/Robot.h"
#include "ui/scene/CameraPose.h"

namespace ghostlab::ui {

enum class RightTab : std::uint8_t { Filters, Metrics, Spotlights, ColourBlocks, Map, Labels, Runs, Connect };
const char* toString(RightTab t);
bool parseRightTab(const std::string& s, RightTab& out);

/// The side panels' widths until the user drags their inner edges (pixels).
inline constexpr float kDataPanelWidth = 270, kRightPanelWidth = 330;
/// What a dragged side panel may be: no narrower than this, no wider than its share of the
/// window (ui/panels/WindowLayout).
inline constexpr float kMinSidePanelWidth = 160, kMaxSidePanelWidth = 4000;

struct PanelsOpen {
  bool data = true;
  bool right = true;
  bool timeline = true;
  bool log = true;       // the log under the timeline (collapsed = header only)
  bool logExpanded = false;
  bool statusBar = true;
  bool legend = true;
  bool toolStrip = true;
  bool help = false;
  bool fileBrowser = false;
  float dataWidth = kDataPanelWidth;    // as asked for; the layout fits it to the window
  float rightWidth = kRightPanelWidth;
  bool operator==(const PanelsOpen&) const = default;
};

/// Label classes the Data panel can hide.
struct LabelClassesShown {
  bool unknown = true, staticPts = true, ghosts = true;
  /// The class file's further classes (dynamic, sensor noise, ...), by their index among
  /// them (code - label::kOtherBase): 0 hides one; a class past the end is shown.
  std::vector<std::uint8_t> others;
  bool otherShown(std::size_t k) const { return k >= others.size() || others[k]; }
  bool allOthersShown() const { return std::find(others.begin(), others.end(), std::uint8_t(0)) == others.end(); }
  /// Shows (hides) further class k, growing `others` as needed.
  void showOther(std::size_t k, bool shown) {
    if (k >= others.size()) others.resize(k + 1, 1);
    others[k] = shown ? 1 : 0;
  }
};

/// The labeling tools' settings (ui/tools), so a UI render shows the active tool.
struct ToolState {
  std::string tool = "orbit";    // orbit | rectangle | lasso | brush | box
  std::string mode = "replace";  // replace | add | subtract
  bool visibleOnly = false;      // depth-tested selection (else through the cloud)
  float brushRadius = 20.0f;     // pixels
  float growRadius = 0.05f;      // m
};

struct AppState {
  PanelsOpen panels;
  RightTab rightTab = RightTab::Filters;
  /// A name from ui/colour/ColourModes; "" = the shown session's first look
  /// (firstLookColourMode), chosen anew for each session opened until the user picks one.
  std::string colourMode;
  float pointSize = 2.0f;
  std::vector<std::uint8_t> robotShown;  // one per robot (empty = all shown)
  std::array<bool, kSensorKindCount> sensorShown{true, true, true, true, true, true, true, true};  // by SensorKind
  LabelClassesShown labelsShown;
  bool labelsFromHand = false;  // label-class visibility uses hand labels (else truth)
  bool showTrajectories = true, showBodies = true, showFloorPlane = false;
  double time = 1e30;          // timeline cut (s); clamped to the session's span
  double playSpeed = 1.0;
  bool playing = false;
  /// Preset: top, front, side, iso, robot:ID@T (ui/scene/CameraPose.h); "" = the shown
  /// session's first look (firstLookView: iso, or front for a lone camera's cloud).
  std::string view;
  /// The world's up: "" = the source's (io finds it), else z, y or optical (--up, View > Up).
  std::string up;
  std::optional<CameraPose> camera;  // explicit camera (overrides `view`)
  /// Selection: explicit point indices, or the points inside a box (both may be given).
  std::vector<std::uint32_t> selectedPoints;
  std::optional<Eigen::AlignedBox3f> selectedBox;
  ToolState tools;
  std::string filterName;       // the filter picked in the Filters panel
  std::string filterParamsJson;  // its parameters as JSON text ("" = defaults)
  /// The Data panel's correction of a benchmark-layout folder's robots (not saved in UI
  /// states): robot `from`'s scans first..last (last < 0: to the end) go to robot `to`.
  struct RobotFix {
    int from = 0, to = 1, first = 0, last = -1;
  } robotFix;

  bool robotVisible(int r) const {
    return robotShown.empty() || (r >= 0 && std::size_t(r) < robotShown.size() && robotShown[std::size_t(r)]);
  }
  bool sensorVisible(SensorKind k) const { return sensorShown[std::size_t(k)]; }
};

/// JSON text of the state.
std::string toJson(const AppState& s);
/// Parses a state; keys left out keep their defaults. Throws std::invalid_argument naming
/// `source` and the key for a bad value or an unknown key.
AppState appStateFromJson(const std::string& json, const std::string& source);
AppState readAppState(const std::string& path);
/// The "panels" object alone (the window keeps it between runs: ui/app/PanelLayoutFile).
std::string panelsToJson(const PanelsOpen& p);
PanelsOpen panelsFromJson(const std::string& json, const std::string& source);

}  // namespace ghostlab::ui
