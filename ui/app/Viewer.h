#pragma once
// The GhostLab window's logic, one frame at a time, on any RenderBackend: a GLFW window
// (app/gui_main.cpp feeds it the window's events) or an offscreen backend (`render --ui`,
// `--play` replays, tests). Each frame: finished background jobs are applied, the frame's
// input events go to ImGui and the camera, the panels are drawn, the 3-D scene is drawn
// (the LOD subsample while the camera moves, every point at rest) and ImGui over it.
// VTK and ImGui stay behind the pimpl.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/Progress.h"
#include "core/model/Session.h"
#include "ui/state/AppState.h"
#include "ui/state/InputEvent.h"
#include "ui/state/LogBook.h"
#include "ui/panels/PanelContext.h"
#include "ui/render/RgbaImage.h"

namespace ghostlab::ui {

class RenderBackend;
class LabelingTools;
class EditorBinding;
class MapBinding;
class LiveBinding;

/// Loads a source ("sim:NAME[:SEED]", a session or benchmark folder, a PCD, a PLY) on a
/// worker thread; throws with a one-line message naming the file and the problem.
using SessionLoader = std::function<Session(const std::string& source, Progress& progress)>;

struct ViewerOptions {
  SessionLoader loader;
  std::string demoSource = "sim:lap-laser";  // what "" opens
  /// Jobs are waited for at the end of the frame that started them (replays and tests:
  /// the same events give the same frames whatever the machine's speed).
  bool synchronousJobs = false;
  std::string recentFile;  // "" = ~/.config/ghostlab/recent.json; "-" = keep none
  /// The panel layout kept between runs (ui/app/PanelLayoutFile): read when the viewer
  /// starts (it replaces the initial state's panels), written when it goes. "" = none
  /// (offscreen runs and tests keep to the state they are given).
  std::string panelLayoutFile;
  std::string screenshotDir = ".";
  // LOD: frame time aimed at while the camera moves. 60 ms (16 fps) leaves a live intake,
  // a recolour or a selection about 40 ms before the frame passes the 100 ms block limit.
  double targetFrameMs = 60;
  // LOD: frame time aimed at by motion frames that write their subsample afresh (a live
  // intake's, nearly every frame): on 2 cores their cost doubles from one moment to the
  // next with what else runs (the stream, a filter), so they aim at half the 100 ms block
  // limit. Measured on the live rows (bench --ui --filter ui/live/): a frame over 100 ms
  // in 9 of 50 rows aiming at 60 ms, in 3 of 65 aiming at 50 (103-133 ms), and 24-39 fps
  // in the rows instead of 19-36.
  double refilledFrameMs = 50;
  std::size_t minLodPoints = 20000;  // LOD: never fewer points than this while moving
  /// At rest, a cloud over the LOD budget is drawn over several frames (the subsample,
  /// then budget-sized steps) instead of in one long frame.
  bool progressive = true;
  double stepFrameMs = 50;  // progressive: frame time aimed at by each step (under the 100 ms block limit)
  double autosaveSeconds = 60;       // hand labels autosaved to <session>.recovery.label
  /// Where the labels of simulated teams are kept ("" = nowhere: they can be exported
  /// only, and offscreen renders never pick up labels saved by someone's session).
  std::string labelsDir;
  /// Who labels (--annotator, the config's "annotator", $USER): kept in the labels' sidecar.
  std::string annotator;
  /// A merged label file (labels merge --policy review) whose review opens with the first
  /// session shown (--review): the Labels tab, the "labels" colours, the first cluster framed.
  std::string review;
  /// Wakes the window from its sleep at rest, from any thread (glfwPostEmptyEvent): called
  /// as a job finishes and as a live source's message comes in. Empty offscreen.
  std::function<void()> wake;
};

class Viewer : private ViewerCommands {
 public:
  Viewer(RenderBackend& backend, ViewerOptions options, AppState initial = {});
  ~Viewer() override;
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Starts loading `source` ("" = the demo team) in the background.
  void open(const std::string& source) override;
  /// Shows a session loaded elsewhere (benchmarks, tests).
  void show(std::shared_ptr<Session> session, std::string source);
  /// Shows a session that has just loaded as open() does: what showing it costs a point
  /// (its colours in the mode it opens in, its bounds, an empty selection's bytes: at
  /// 36.8 M points 0.5 s of page faults and passes on the UI thread) is made on a job
  /// thread first, and a later frame shows it. Nothing may change the session meanwhile.
  void showLoaded(std::shared_ptr<Session> session, std::string source);
  /// Draws one frame with the events that arrived since the last one; dt in seconds.
  /// Does not present (read the frame with capture() first when you need it).
  void frame(const std::vector<InputEvent>& events, double dt);
  /// The frame just drawn (RGBA, top row first).
  RgbaImage capture();
  /// Waits for the background jobs and applies their results.
  void waitForJobs();

  bool quitRequested() const;
  /// Quits as Ctrl+Q does (the window's close button): asks first when labels are unsaved.
  void requestQuit() { quit(); }
  bool busy() const;
  /// How long a window at rest may sleep before the next frame when no event wakes it
  /// (input, a finished job and a live message do, through ViewerOptions::wake): until the
  /// next deadline, infinity when there is none. Deadlines: the autosave of unsaved labels;
  /// a live stream's intake interval while its source holds frames not yet taken (or
  /// cannot wake the window); the Connect tab's robot table (a second, its ages); the file
  /// browser's listing (a quarter second); a running job's progress bar (a tenth).
  double idleWaitSeconds() const;
  std::uint64_t frameNumber() const;
  AppState& state();
  const LogBook& log() const;
  const FrameStats& stats() const;
  const Session* session() const;
  const std::vector<MetricsRow>& metrics() const;
  /// The LOD budget (points) currently used while the camera moves.
  std::size_t lodBudget() const;
  /// The camera is moving this frame (LOD subsample drawn).
  bool coarse() const;
  /// The last frame showed every drawn point (false while a progressive draw is under way).
  bool converged() const;
  /// Milliseconds the last recolouring took.
  double lastRecolourMs() const;
  /// Forces the next frames to draw the subsample (benchmarks of motion).
  void simulateMotion(bool moving);
  /// Hand-labeling of the open session (null before one is shown).
  LabelingTools* labeling();
  /// The analyst's editors (VFA editor, tab states, run history, debounced re-run) and
  /// the map tab, as the panels edit them.
  EditorBinding& editors();
  MapBinding& map();
  /// The Connect tab's live source and continuous filter.
  LiveBinding& live();
  /// The keep mask the outcome colours show (the last filter run, one-shot or continuous).
  const Mask* filterMask() const;
  /// World -> clip matrix of the 3-D view as drawn now (picking, tests of box drags).
  Eigen::Matrix4d worldToClip() const;

 private:
  // ViewerCommands
  void runFilter(const std::string& name) override;
  void cancelJob(std::uint64_t id) override;
  void applyView(const std::string& view) override;
  void saveScreenshot(const std::string& path) override;
  void quit() override;
  void stateChanged() override;
  void setRobotBody(int robot, const RobotBody& body) override;

 public:
  /// The Data panel's correction of a benchmark-layout folder's robots (ViewerCommands):
  /// robot `from`'s scans first..last go to robot `to`, robot_ids.txt is written beside pcd/
  /// and the folder reopened. An error in the log (and nothing written) for another source.
  void reassignScans(int from, std::size_t first, std::size_t last, int to) override;

 private:
  /// Acts on the editor and map tabs' events (re-runs, sweeps, map jobs).
  void afterEditorPanels(double dt);
  /// Fits the floor plane for the view in the background (shown when the fit comes back).
  void fitFloorPlane();
  /// What showLoaded() makes on a job thread (Viewer.cpp).
  struct LoadedParts;
  /// show(), with those parts when there are.
  void showSession(std::shared_ptr<Session> session, std::string source, LoadedParts* prepared);

  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
