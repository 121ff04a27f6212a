#pragma once
// The viewer's side of the analyst's editors (issue 7): it keeps the VFA editor, the Filters
// tab's parameter form, the tabs' states, the run history and the debounced re-run, and
//   - before the panels: takes a parameter set the UI state names (filter_params) into the
//     form, and mirrors the VFA editor into the form's "vfa" (the editor owns the boxes);
//   - after the panels: schedules a re-run when a tab changed something (a VFA tab: the
//     VFA; the form: its picked filter), starts that job when the pause has passed (one
//     RerunScheduler for both), saves or loads the form's parameter file, runs the Runs
//     tab's sweeps and re-runs, and hands finished results to the viewer (keep mask +
//     metrics row) and the run history;
//   - in the 3-D view: the spotlight boxes to draw (translucent, the selected one with
//     handles, or the traced construction step), the colours laid over the cloud (a
//     block's removed points, a step's slice and distant points), and box drags: a press
//     on a handle grabs it (core BoxDrag), each move re-applies the ray, release ends it.
// Deterministic viewers (replays, tests) debounce on the frame time they are given
// (FrameClock) so the same events re-run at the same frame; windows use the steady clock.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/FilterParamsForm.h"
#include "core/analysis/RerunScheduler.h"
#include "core/analysis/RunHistory.h"
#include "core/analysis/VfaEditor.h"
#include "core/metrics/FloorPlane.h"
#include "core/model/Session.h"
#include "ui/app/ImGuiLayer.h"
#include "ui/state/LogBook.h"
#include "ui/colour/ColourModes.h"
#include "ui/jobs/JobRunner.h"
#include "ui/panels/EditorTabs.h"
#include "ui/panels/PanelContext.h"
#include "ui/scene/Scene.h"

namespace ghostlab::ui {

/// A clock that moves only when told (by the frames' time steps).
class FrameClock : public Clock {
 public:
  double now() const override { return t_; }
  void advance(double seconds) { t_ += seconds; }

 private:
  double t_ = 0;
};

/// What the binding needs of the viewer for one frame.
struct EditorHost {
  JobRunner& jobs;
  std::shared_ptr<Session> session;  // null: nothing open
  LogBook& log;
  bool deterministic = false;        // leave wall-clock times out of messages
  /// Shows a finished run: its keep mask and (with labels) its metrics row. UI thread.
  std::function<void(Mask keep, std::optional<MetricsRow> row)> show;
  /// The window's state: the form's filter and parameters are written to filterName and
  /// filterParamsJson (so a saved UI state pins them). Null: not written.
  AppState* state = nullptr;
};

class EditorBinding {
 public:
  explicit EditorBinding(bool deterministic, double pauseSeconds = 0.4);

  VfaEditor editor;
  SpotlightPanelState spotlights;
  ColourBlockPanelState colourBlocks;
  RunHistoryPanelState runs;
  RunHistory history;
  FilterParamsForm form;       // the Filters tab's parameters
  FiltersTabState filters;

  /// The tabs' view of this binding for PanelContext (events cleared).
  EditorTabs* tabs();
  /// A new session is shown: the traced steps, highlights and cached planes refer to the old one.
  void sessionChanged();
  /// Before the panels are drawn: a new `state.filterParamsJson` (a UI state file's) is
  /// taken into the form (errors to the log), without a re-run; a filter the state names
  /// (the menu's pick) is picked; the form's VFA mirrors the editor. The form's pick and
  /// parameters are written back to the state (filterName, filterParamsJson).
  void beforePanels(AppState& state, LogBook& log);
  /// After the panels were drawn: acts on the tabs' events, starts due re-runs.
  void afterPanels(double dt, EditorHost& host);
  /// A copy of the form's filter called `name` with its parameters (VFA: the editor's),
  /// null when the form has none: what the Run button runs.
  std::unique_ptr<Filter> formFilter(const std::string& name);
  /// Schedules a re-run (the editor was changed outside the tabs).
  void changed();

  /// The pointer in the 3-D view; true while a box drag owns it (the camera must not move).
  /// `inView`: the pointer is over the view and not over a panel; `editable`: the
  /// Spotlights tab is open.
  bool pointer(const PointerState& p, bool inView, bool editable, const Eigen::Matrix4d& worldToClip, int width,
               int height);
  bool dragging() const { return drag_.has_value(); }

  /// Boxes for the scene: `spotlightsTab` / `colourTab` say which tab is open.
  std::vector<SceneBox> sceneBoxes(bool spotlightsTab) const;
  /// A number that changes whenever the overlay colours or boxes would.
  std::uint64_t viewKey(bool spotlightsTab, bool colourTab) const;
  /// Lays the highlight colours over `c` (one RGB per fused point).
  void overlay(Colouring& c, bool spotlightsTab, bool colourTab) const;

  /// The spotlights the last VFA run used (automatic or edited).
  const std::vector<Eigen::AlignedBox3f>& spotlightsInUse() const { return inUse_; }
  const std::optional<Mask>& lastMask() const { return lastMask_; }
  const RerunScheduler& scheduler() const { return rerun_; }

 private:
  void startRerun(const RerunTicket& ticket, EditorHost& host);
  void saveParams(LogBook& log);
  void loadParams(LogBook& log);
  void mirrorVfa();
  void followState(AppState& state, bool paramsChanged);
  void startSweep(EditorHost& host);
  void startHistoryRerun(std::uint64_t id, EditorHost& host);

  FrameClock frameClock_;
  SteadyClock steadyClock_;
  bool deterministic_;
  RerunScheduler rerun_;
  std::optional<EditorTabs> tabs_;
  std::vector<Eigen::AlignedBox3f> inUse_;
  std::optional<Mask> lastMask_;
  std::optional<BoxDrag> drag_;  // the handle being dragged
  std::size_t dragBox_ = 0;      // of this box
  bool wasDown_ = false;
  std::shared_ptr<std::optional<FloorPlaneStats>> plane_ = std::make_shared<std::optional<FloorPlaneStats>>();
  std::uint64_t sessionEpoch_ = 0;
  // What the scheduled re-run runs: the VFA editor's filter, or the form's picked filter.
  enum class RerunOf { Vfa, Form } rerunOf_ = RerunOf::Vfa;
  std::string rerunName_;           // RerunOf::Form: the form's filter that changed
  std::uint64_t formRevision_ = 0;  // the form's revision last acted on
  std::string stateParams_;         // the state's filterParamsJson last taken or written
  std::string stateName_;           // the form's filter last written to the state
};

}  // namespace ghostlab::ui
