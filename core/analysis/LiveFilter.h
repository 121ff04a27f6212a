#pragma once
// A filter kept running over a session that grows while a team streams in, as the paper's
// map server does: runs are throttled (at most one at a time, at most every
// `minInterval` seconds, and a whole-cloud run leaves the core idle for as long as it took
// again so ingest is never starved), and each run covers the frames that arrived.
//
// Which filters run incrementally, and why:
//   position, direction, body (and pipelines made only of them) decide each point from its
//   own frame alone: the frame's points, its sensor origin and where its team-mates were at
//   its stamp (core/filters/TeamPoses: interpolated between the mates' frames around it).
//   A frame's outcome is final ("settled") once every other robot has a frame stamped at or
//   after it; until then it is computed provisionally and computed again on the next run.
//   A robot joining later changes every frame's team, so all frames are computed again.
//   These runs cost the unsettled frames' points only.
//   frequency, visibility, occupancy, vfa, fd (frequency is in it) and other pipelines need
//   global state (voxel counts, columns, free-space carving, spotlights from the whole
//   cloud): every run is a whole-cloud run, throttled.
// Either way, a run over the final session gives exactly the mask of one run of the filter
// on it (tests/core/AnalysisLiveFilterTest.cpp).
// The session a run reads must not change while it is computed: run it on the thread that
// appends, or on a replica (core/analysis/SessionReplica) the run owns meanwhile.
#include <cstddef>
#include <memory>
#include <vector>

#include "core/Progress.h"
#include "core/filters/Filter.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab {

struct LiveFilterOptions {
  double minInterval = 0.5;  // s between run starts
  /// A whole-cloud run waits at least its own duration times this before the next starts.
  double idleFactor = 1.0;
};

/// One planned run: the session prefix it covers and, for an incremental run, the points
/// it (re)computes.
struct LiveFilterRun {
  std::size_t frames = 0, points = 0, robots = 0;
  bool whole = true;
  Mask active;                        // incremental: 1 on the points computed this run
  std::vector<std::size_t> settles;   // incremental: frames final after this run
  std::size_t computedPoints = 0;
};

/// Per robot (the robot that scanned the point): kept / removed, and the truth layer's
/// ghosts among them when the session has one.
struct RobotFilterCounts {
  std::size_t kept = 0, removed = 0, ghosts = 0, ghostsRemoved = 0;
};

class LiveFilter {
 public:
  explicit LiveFilter(std::unique_ptr<Filter> filter, LiveFilterOptions options = {});

  /// True for filters that decide each point from its own frame (see above).
  static bool perFrame(const Filter& filter);

  const Filter& filter() const { return *filter_; }
  bool incremental() const { return incremental_; }

  /// A run should start now: none is running, the throttle has passed and `session` has
  /// frames the mask does not cover finally.
  bool due(const Session& session, double now) const;
  /// The last run read `session` as it is now: the mask is that of one run on it.
  bool upToDate(const Session& session) const;

  /// Plans a run over `session` as it is now and marks it running.
  LiveFilterRun plan(const Session& session, double now);
  /// Computes a planned run (any thread; reads `session` only). Throws Cancelled.
  static Mask compute(const Filter& filter, const Session& session, const LiveFilterRun& run, Progress* progress);
  /// Takes a computed run's result; `now` is when it ended.
  void merge(const LiveFilterRun& run, const Mask& result, double now);
  /// The planned run was given up (cancelled, failed): the next one plans again.
  void abandon(double now);
  /// plan + compute + merge on the calling thread (headless).
  void runNow(const Session& session, double now, Progress* progress = nullptr);

  bool running() const { return running_; }
  /// The mask so far (covers coveredPoints()).
  const Mask& mask() const { return mask_; }
  /// The mask for a session of `points` points: what has not been filtered yet is kept.
  Mask maskFor(std::size_t points) const;
  std::size_t coveredFrames() const { return coveredFrames_; }
  std::size_t coveredPoints() const { return mask_.size(); }
  std::size_t settledFrames() const;
  std::size_t runs() const { return runs_; }
  double lastRunSeconds() const { return lastRunSeconds_; }
  double totalRunSeconds() const { return totalRunSeconds_; }
  /// Points computed over all runs (incremental runs: far fewer than runs x points).
  std::size_t computedPoints() const { return computedPoints_; }

 private:
  std::unique_ptr<Filter> filter_;
  LiveFilterOptions opt_;
  bool incremental_;
  Mask mask_;
  std::vector<std::uint8_t> settled_;  // per frame (incremental)
  std::size_t settledRobots_ = 0;      // robots in the session when those settled
  std::size_t coveredFrames_ = 0;
  bool running_ = false;
  double runStarted_ = -1e300, nextAllowed_ = -1e300;
  std::size_t runs_ = 0, computedPoints_ = 0;
  double lastRunSeconds_ = 0, totalRunSeconds_ = 0;
};

/// Kept / removed (and ghosts) per robot over the points `keep` covers (a prefix of the
/// session's cloud).
std::vector<RobotFilterCounts> countByRobot(const Session& session, const Mask& keep);

}  // namespace ghostlab
