#pragma once
// What every panel sees: the UI state it edits, the session it shows (read-only), the log,
// running jobs, the last colouring's legend, the metrics of past runs, and the commands it
// may ask the viewer for. Panels draw with ImGui and never touch VTK or the session.
#include <cstdint>
#include <string>
#include <vector>

#include "core/metrics/FilterEvaluation.h"
#include "core/model/Session.h"
#include "ui/state/AppState.h"
#include "ui/state/LogBook.h"
#include "ui/state/VisiblePoints.h"
#include "ui/colour/ColourModes.h"
#include "ui/jobs/JobRunner.h"
#include "ui/timeline/TimelineCut.h"

namespace ghostlab::ui {

class LabelingTools;

struct EditorTabs;   // ui/panels/EditorTabs.h
struct MapTab;       // ui/panels/MapPanel.h
struct ConnectTab;   // ui/panels/ConnectPanel.h

/// One filter run as the Metrics panel lists it.
struct MetricsRow {
  std::string filter;
  FilterEvaluation eval;
};

/// Frame timing and sizes for the status bar.
struct FrameStats {
  double frameMs = 0, fps = 0;  // from one frame's start to the next's
  // The last frame's own work (its start to its end), and whether the window waited for
  // input after it (at rest, so frameMs and fps measure the wait, not the drawing).
  double workMs = 0;
  bool idle = false;
  double lastRecolourMs = 0;
  std::size_t drawnPoints = 0;
  bool coarse = false;  // the LOD subsample was drawn
  // While the cloud is drawn progressively at rest: the render under way and how many the
  // progression takes (0 when it is complete or not progressive).
  std::size_t fillStep = 0, fillSteps = 0;
};

/// Requests from panels; the viewer carries them out (in the same frame, or as a job).
class ViewerCommands {
 public:
  virtual ~ViewerCommands() = default;
  virtual void open(const std::string& source) = 0;
  virtual void runFilter(const std::string& name) = 0;
  virtual void cancelJob(std::uint64_t id) = 0;
  /// "top", "front", "side", "iso", "robot:ID@T", "reset" or "focus".
  virtual void applyView(const std::string& view) = 0;
  virtual void saveScreenshot(const std::string& path) = 0;
  virtual void quit() = 0;
  /// The state's colour mode, visibility or point size changed: rebuild what depends on it.
  virtual void stateChanged() = 0;
  /// The user edited an imported robot's body (the Data panel): the filters use it from their
  /// next run.
  virtual void setRobotBody(int robot, const RobotBody& body) = 0;
  /// The user corrects which robot took which scans of a benchmark-layout folder (the Data
  /// panel): robot `from`'s scans first..last go to robot `to` (one past the last: a new
  /// robot); the viewer writes robot_ids.txt beside pcd/ and reopens the folder.
  virtual void reassignScans(int from, std::size_t first, std::size_t last, int to) = 0;
};

/// A panel's rectangle in window pixels.
struct PanelRect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct PanelContext {
  AppState& state;
  ViewerCommands& commands;
  const Session* session = nullptr;  // null until a session is open
  std::string source;                // what is open ("sim:..." or a path)
  const LogBook& log;
  std::vector<JobView> jobs;
  const Legend* legend = nullptr;
  const std::vector<MetricsRow>& metrics;
  const LabelCounts* truthCounts = nullptr;
  const LabelCounts* handCounts = nullptr;
  TimelinePlayer& player;
  FrameStats stats;
  const std::vector<std::string>& recent;
  std::string backend;
  std::size_t selected = 0;  // points in the selection
  bool selectTab = false;    // open the state's right tab this frame (else ImGui keeps the user's)
  std::string colourError;   // why the chosen colour mode cannot be shown ("" = it is)
  LabelingTools* labeling = nullptr;    // hand-labeling of the open session (ui/tools)
  const Mask* lastFilterMask = nullptr;  // the last filter's keep mask (pre-labeling)
  // The editor, map and live tabs' states (null: the tab is not offered).
  EditorTabs* editorTabs = nullptr;
  MapTab* mapTab = nullptr;
  ConnectTab* connectTab = nullptr;
  // The last open: its job (0: none started; shown while it is among `jobs`) and source.
  std::uint64_t openJob = 0;
  std::string opening{};
  bool robotIdsEditable = false;  // a benchmark-layout folder: its scans' robots can be corrected
};

}  // namespace ghostlab::ui
