// Continuous filtering over a session that grows frame by frame (core/analysis/LiveFilter):
// after the last frame, the mask equals one run of the filter on the final session, for
// the incremental (per-frame) filters and the throttled whole-cloud ones; incremental runs
// compute far fewer points than whole re-runs would; the throttle; the replica is exact.
#include <gtest/gtest.h>

#include "core/analysis/LiveFilter.h"
#include "core/analysis/SessionReplica.h"
#include "core/filters/FilterRegistry.h"
#include "core/sim/TeamSimulator.h"

using namespace ghostlab;

namespace {

const Session& team() {
  static const Session s = [] {
    sim::ScenarioSpec spec;
    spec.robots = {sim::teamRobot(0, SensorKind::DownLaser), sim::teamRobot(1, SensorKind::DownLaser),
                   sim::teamRobot(2, SensorKind::DownLaser)};
    spec.track.laps = 0.5;
    spec.frameRate = 2.0;
    spec.maxFramesPerRobot = 12;
    const Session all = sim::simulate(spec, 7);
    // Robot 2 joins late (its first 2 s are not in the stream): frames of the others that
    // were final without it must be computed again when it joins.
    Session late;
    late.robots = all.robots;
    late.room = all.room;
    for (const Frame& f : all.frames()) {
      if (f.meta.robot == 2 && f.meta.stamp < 2.0) continue;
      FrameData d;
      d.meta = f.meta;
      d.points.xyz = f.localXyz;
      d.truth.assign(all.truth().codes.begin() + std::ptrdiff_t(f.offset),
                     all.truth().codes.begin() + std::ptrdiff_t(f.offset + f.count));
      late.append(std::move(d), PoseSource::AsGiven);
    }
    return late;
  }();
  return s;
}

struct Streamed {
  std::size_t runs = 0, computed = 0;
  Mask mask;
  bool upToDate = false;
};

/// Streams `full` in `step`-frame batches into a growing replica, running the live filter
/// whenever it is due (the clock moves 1 s a batch), then finishes as `ghostlab live` does.
Streamed stream(const std::string& name, std::size_t step) {
  const Session& full = team();
  Session growing;
  LiveFilter lf(makeFilter(name), {0.5, 1.0});
  double now = 0;
  for (std::size_t upTo = step; upTo < full.frames().size() + step; upTo += step) {
    catchUpReplica(full, growing, upTo);
    now += 1.0;
    if (lf.due(growing, now)) lf.runNow(growing, now);
  }
  now += 10;
  if (!lf.upToDate(growing)) lf.runNow(growing, now);
  return {lf.runs(), lf.computedPoints(), lf.maskFor(growing.pointCount()), lf.upToDate(growing)};
}

}  // namespace

TEST(LiveFilter, ReplicaIsAnExactCopy) {
  const Session& full = team();
  Session r;
  EXPECT_EQ(catchUpReplica(full, r, 5), 5u);
  EXPECT_EQ(catchUpReplica(full, r), full.frames().size() - 5);
  EXPECT_EQ(catchUpReplica(full, r), 0u);
  ASSERT_EQ(r.pointCount(), full.pointCount());
  EXPECT_EQ(r.cloud().xyz, full.cloud().xyz);
  EXPECT_EQ(r.cloud().rgb, full.cloud().rgb);
  ASSERT_EQ(r.frames().size(), full.frames().size());
  for (std::size_t f = 0; f < full.frames().size(); ++f) {
    EXPECT_EQ(r.frames()[f].offset, full.frames()[f].offset) << f;
    EXPECT_EQ(r.frames()[f].count, full.frames()[f].count) << f;
  }
  ASSERT_TRUE(r.hasTruth());
  EXPECT_EQ(r.truth().codes, full.truth().codes);
}

TEST(LiveFilter, WhichFiltersAreIncremental) {
  EXPECT_TRUE(LiveFilter::perFrame(*makeFilter("position")));
  EXPECT_TRUE(LiveFilter::perFrame(*makeFilter("direction")));
  EXPECT_TRUE(LiveFilter::perFrame(*makeFilter("body")));
  for (const char* n : {"frequency", "visibility", "occupancy", "vfa", "fd", "pipeline"})
    EXPECT_FALSE(LiveFilter::perFrame(*makeFilter(n))) << n;
}

TEST(LiveFilter, IncrementalFiltersEndWithTheMaskOfOneRunOnTheFinalSession) {
  const Session& full = team();
  ASSERT_GT(full.frames().size(), 20u);
  for (const char* name : {"position", "direction", "body"}) {
    const Streamed s = stream(name, 2);
    const Mask once = makeFilter(name)->run(full);
    EXPECT_TRUE(s.upToDate) << name;
    EXPECT_EQ(s.mask, once) << name;
    EXPECT_GT(s.runs, 5u) << name;
    // Each run computed only the frames not yet final: much less than a whole re-run each time.
    EXPECT_LT(s.computed, s.runs * full.pointCount() / 3) << name;
    EXPECT_GT(std::count(once.begin(), once.end(), std::uint8_t(0)), 0) << name << " removes nothing here";
  }
}

TEST(LiveFilter, WholeCloudFiltersEndWithTheMaskOfOneRunAfterTheFinalRun) {
  const Session& full = team();
  for (const char* name : {"frequency", "visibility", "fd"}) {
    const Streamed s = stream(name, 4);
    EXPECT_TRUE(s.upToDate) << name;
    EXPECT_EQ(s.mask, makeFilter(name)->run(full)) << name;
  }
}

TEST(LiveFilter, ThrottleAndOneRunAtATime) {
  const Session& full = team();
  Session g;
  catchUpReplica(full, g, 4);
  LiveFilter lf(makeFilter("frequency"), {0.5, 1.0});
  EXPECT_FALSE(lf.incremental());
  ASSERT_TRUE(lf.due(g, 0.0));
  const LiveFilterRun run = lf.plan(g, 0.0);
  EXPECT_TRUE(lf.running());
  EXPECT_FALSE(lf.due(g, 5.0));  // one at a time
  catchUpReplica(full, g, 8);    // frames arrive meanwhile (the run reads its own copy in the GUI)
  Session frozen;
  catchUpReplica(full, frozen, 4);
  lf.merge(run, LiveFilter::compute(lf.filter(), frozen, run, nullptr), 2.0);  // the run took 2 s
  EXPECT_EQ(lf.coveredFrames(), 4u);
  EXPECT_EQ(lf.maskFor(g.pointCount()).size(), g.pointCount());
  // A whole-cloud run of 2 s leaves 2 s idle before the next.
  EXPECT_FALSE(lf.due(g, 3.9));
  EXPECT_TRUE(lf.due(g, 4.1));
  EXPECT_FALSE(lf.upToDate(g));
  // Computing against a session that changed since the plan is refused.
  const LiveFilterRun next = lf.plan(frozen, 4.1);
  EXPECT_THROW(LiveFilter::compute(lf.filter(), g, next, nullptr), std::logic_error);
  lf.abandon(4.1);
  EXPECT_FALSE(lf.running());
}

TEST(LiveFilter, CountsPerRobot) {
  const Session& full = team();
  const Mask keep = makeFilter("position")->run(full);
  const auto c = countByRobot(full, keep);
  ASSERT_EQ(c.size(), full.robots.size());
  std::size_t kept = 0, removed = 0, ghosts = 0;
  for (const auto& r : c) kept += r.kept, removed += r.removed, ghosts += r.ghosts;
  EXPECT_EQ(kept + removed, full.pointCount());
  EXPECT_EQ(removed, std::size_t(std::count(keep.begin(), keep.end(), std::uint8_t(0))));
  EXPECT_EQ(ghosts, full.truth().countGhosts());
}
