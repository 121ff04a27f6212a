#pragma once
// The viewer's side of the Connect tab: the live source (io/ros/RosLiveSource for a ROS 1
// master, io/ros2/FoxgloveLiveSource for ROS 2 robots through a Foxglove bridge) opened
// and closed on the tab's request (or a source attached by a benchmark or a test), its
// frames appended to the session the viewer shows as they arrive (each frame of the window:
// what is ready, never waiting), the per-robot status table filled from the source, and
// continuous filtering as the paper's map server does it (core/analysis/LiveFilter):
//   - the filter runs as a job of the viewer's JobRunner on a replica of the streamed
//     session (core/analysis/SessionReplica), brought up to date on the UI thread between
//     runs, so intake never waits for a run and a run never reads what the UI appends;
//   - runs are throttled (per-frame filters incremental, the others whole-cloud runs that
//     leave the core idle as long as they took), and each result becomes the view's mask
//     (outcome colours), padded with "kept" for frames that arrived since.
// Without ROS 1 (GHOSTLAB_WITH_ROS unset) the tab offers the Foxglove bridge only.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "core/model/Labels.h"
#include "core/model/Session.h"
#include "io/FrameSource.h"
#include "ui/state/LogBook.h"
#include "ui/panels/ConnectPanel.h"

namespace ghostlab {
class Clock;
}

namespace ghostlab::ui {

class JobRunner;

struct LiveHost {
  LogBook& log;
  std::shared_ptr<Session> session;  // what the viewer shows
  std::string source;                // its name ("live:URI" while connected)
  /// A job reads the session: frames wait in the source (nothing is lost) until it ends.
  /// (The viewer leaves out the jobs that do not: this binding's filter runs, and filter
  /// runs on a copy.)
  bool sessionInUse = false;
  /// Shows a new, empty session named `source` for the frames to stream into.
  std::function<void(std::shared_ptr<Session>, std::string source)> show;
  /// Frames were appended to the shown session (refresh the scene incrementally).
  std::function<void(std::size_t frames)> grew;
  /// Where continuous filter runs go (null: they run here, on the UI thread).
  JobRunner* jobs = nullptr;
  /// The continuous filter's mask for the shown session as it is now (one byte a point).
  std::function<void(Mask)> filtered = nullptr;
  /// Replays and tests: no throttle, so the same events give the same runs and frames.
  bool deterministic = false;

};

class LiveBinding {
 public:
  LiveBinding();
  ~LiveBinding();
  LiveBinding(const LiveBinding&) = delete;
  LiveBinding& operator=(const LiveBinding&) = delete;

  /// The Connect tab is offered (always: a Foxglove bridge needs no ROS install).
  static bool available();
  ConnectTab tab;
  /// Frames are taken from the source at most this often (s; deterministic viewers: every
  /// frame): each intake refreshes the scene over the whole cloud (colours, drawn points,
  /// GPU buffers), so batching them keeps window frames short at millions of points a second.
  double intakeInterval = 0.1;
  /// The clock of the intake interval and the filter's throttle (tests: a clock they step;
  /// it must outlive the binding). Null: the steady clock.
  void useClock(const Clock* clock);
  /// The tab for PanelContext.
  ConnectTab* tabForPanel() { return available() ? &tab : nullptr; }

  /// After the panels: connect / disconnect as asked, then stream what is ready and keep
  /// the continuous filter going.
  void afterPanels(LiveHost& host);
  void disconnect();
  /// Streams `source` as if connected (benchmarks, tests: no master); the next afterPanels
  /// shows a new session named `name` for it. Replaces a connection.
  void attach(std::unique_ptr<io::FrameSource> source, std::string name);
  /// A job of this binding (the viewer does not count it as holding the shown session):
  /// the running one, or one whose outcome the job runner has not reported yet.
  bool ownsJob(std::uint64_t id) const;
  /// The job runner reports this job's outcome: true if the job was this binding's, which
  /// then forgets it. (A run's result is taken from its mailbox, often a frame before the
  /// runner reports the job done.)
  bool takeOutcome(std::uint64_t id);
  /// Frames stream into the viewer source named `source` now.
  bool streaming(const std::string& source) const;
  /// What wakes a window asleep at rest when a message comes in (glfwPostEmptyEvent); the
  /// sources connected from now on are given it (FrameSource::wakeOnArrival).
  void setWake(std::function<void()> wake);
  /// How long a window at rest may sleep for the stream: the intake interval while the
  /// source holds frames not yet taken or cannot wake the window, else until it does
  /// (infinity; also when nothing streams).
  double idleWaitSeconds() const;
  /// Continuous filter runs so far (with the current filter), and the frames its mask covers.
  std::size_t filterRuns() const;
  std::size_t filteredFrames() const;

  /// Appends the frames `source` has ready to `session` (robots the source added join
  /// the session first), up to the frame that brings them to `maxPoints` points (0: all);
  /// returns the frames appended. What afterPanels streams with.
  static std::size_t pump(io::FrameSource& source, Session& session, std::size_t maxPoints = 0);
  /// Points one intake takes at most in an interactive window (the rest waits for the
  /// next): appending, recolouring and listing them stays well inside a frame. At one
  /// intake per intakeInterval that is up to 4 M points/s.
  static constexpr std::size_t kIntakePoints = 400000;

 private:
  void keepFiltering(LiveHost& host);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::ui
