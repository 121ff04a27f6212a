// Continuous filtering through the viewer (the Connect tab's "filter continuously"): frames
// streamed from a live source attached to the viewer's live binding (no master needed), the
// filter kept running as they arrive, the outcome colours following, and after the last
// frame the mask of one run of the filter on the final session; switching the filter or
// unchecking the box.
#include <gtest/gtest.h>

#include <cmath>

#include <chrono>
#include <thread>

#include "core/analysis/RerunScheduler.h"
#include "core/filters/FilterRegistry.h"
#include "core/metrics/GhostCounts.h"
#include "GuiTestSession.h"
#include "QueuedLiveSource.h"
#include "ui/app/LiveBinding.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

// A clock the test steps by hand.
struct SteppedClock : Clock {
  double t = 100.0;
  double now() const override { return t; }
};

/// Serves the frames of a finished session, `release(n)` at a time, as a live source does.
class FeedSource : public livetest::QueuedLiveSource {
 public:
  explicit FeedSource(const Session& s) : full_(s) {}
  std::string name() const override { return "feed"; }
  /// Makes the next n frames ready; false once all were.
  bool release(std::size_t n) {
    for (; n > 0 && next_ < full_.frames().size(); --n, ++next_) {
      const Frame& f = full_.frames()[next_];
      if (std::size_t(f.meta.robot) >= robots_.size()) robots_.assign(full_.robots.begin(), full_.robots.begin() + f.meta.robot + 1);
      FrameData d;
      d.meta = f.meta;
      d.points.xyz = f.localXyz;
      d.truth.assign(full_.truth().codes.begin() + std::ptrdiff_t(f.offset),
                     full_.truth().codes.begin() + std::ptrdiff_t(f.offset + f.count));
      ready_.push_back(std::move(d));
    }
    return next_ < full_.frames().size();
  }

 private:
  const Session& full_;
  std::size_t next_ = 0;
};

ViewerOptions options() {
  ViewerOptions o;
  o.recentFile = "-";
  o.synchronousJobs = true;  // the same frames give the same runs
  return o;
}

std::size_t removed(const Mask& m) { return std::size_t(std::count(m.begin(), m.end(), std::uint8_t(0))); }

}  // namespace

TEST(ConnectLiveFilter, FilterContinuouslyFollowsTheStreamAndEndsWithTheMaskOfOneRun) {
  const Session full = guitest::teamSession();
  auto backend = makeBackend("osmesa", 640, 480);
  AppState st;
  st.panels.right = true;
  st.rightTab = RightTab::Connect;
  Viewer v(*backend, options(), st);
  auto feed = std::make_unique<FeedSource>(full);
  FeedSource& src = *feed;
  v.live().attach(std::move(feed), "live:test");
  ConnectTab& tab = v.live().tab;
  tab.filterContinuously = true;  // what the checkbox sets
  tab.filterName = "position";
  v.frame({}, 1.0 / 30);  // the live session is shown
  ASSERT_NE(v.session(), nullptr);
  std::size_t framesWithMask = 0;
  while (src.release(2)) {
    v.frame({}, 1.0 / 30);
    if (const Mask* m = v.filterMask()) {
      EXPECT_EQ(m->size(), v.session()->pointCount());  // padded: frames not yet filtered are kept
      ++framesWithMask;
    }
  }
  for (int i = 0; i < 3; ++i) v.frame({}, 1.0 / 30);
  ASSERT_EQ(v.session()->pointCount(), full.pointCount());
  EXPECT_GT(framesWithMask, 1u);
  EXPECT_GE(v.live().filterRuns(), 3u);
  ASSERT_NE(v.filterMask(), nullptr);
  const Mask once = makeFilter("position")->run(full);
  const GhostCounts truth = countGhosts(full.truth(), once);
  ASSERT_EQ(truth.ghosts, 40u);  // the fixture's ghosts
  ASSERT_GT(truth.ghostsRemoved, 30u);
  EXPECT_EQ(*v.filterMask(), once);
  EXPECT_EQ(v.state().colourMode, "outcome");
  // The tab's per-robot table: kept / removed and ghosts removed, over the whole stream.
  ASSERT_EQ(tab.filterRows.size(), 2u);
  EXPECT_TRUE(tab.filterHasTruth);
  std::size_t rem = 0, ghosts = 0, ghostsRemoved = 0;
  for (const auto& r : tab.filterRows) rem += r.removed, ghosts += r.ghosts, ghostsRemoved += r.ghostsRemoved;
  EXPECT_EQ(rem, removed(once));
  EXPECT_EQ(ghosts, 40u);
  EXPECT_EQ(ghostsRemoved, truth.ghostsRemoved);
  EXPECT_NE(tab.filterState.find("incremental"), std::string::npos) << tab.filterState;
  for (const auto& e : v.log().entries())  // the runs are the Connect tab's to show, not the Log's
    EXPECT_EQ(e.text.find("live filter"), std::string::npos) << e.text;

  // Another filter (a whole-cloud one) starts over on the same stream.
  tab.filterName = "frequency";
  for (int i = 0; i < 3; ++i) v.frame({}, 1.0 / 30);
  EXPECT_EQ(*v.filterMask(), makeFilter("frequency")->run(full));
  EXPECT_NE(tab.filterState.find("whole cloud"), std::string::npos) << tab.filterState;
  // Unchecked: the runs stop, the last mask stays shown.
  tab.filterContinuously = false;
  v.frame({}, 1.0 / 30);
  EXPECT_EQ(v.live().filterRuns(), 0u);
  EXPECT_TRUE(tab.filterRows.empty());
  EXPECT_NE(v.filterMask(), nullptr);
}

/// Two robots facing each other across a 4 m room, 12 frames each of a 20 000-point wall 9 m away
/// patch: enough that a whole-cloud run outlasts a window frame.
Session bigTeam() {
  Session s = guitest::teamSession();
  Session big;
  big.robots = s.robots;
  for (int t = 0; t < 12; ++t)
    for (int r = 0; r < 2; ++r) {
      FrameData fd;
      fd.meta.robot = r;
      fd.meta.stamp = t;
      fd.meta.estimate = Pose2{r == 0 ? 0.5 : 3.5, 1.0 + 0.2 * t, r == 0 ? 0.0 : M_PI};
      fd.meta.sensorPose = fd.meta.estimate.toIsometry();
      for (int i = 0; i < 20000; ++i) {
        fd.points.xyz.insert(fd.points.xyz.end(), {9.0f, -1.0f + 2.0f * float(i % 200) / 200.0f, 0.02f * float(i / 200)});
        fd.truth.push_back(label::kStatic);
      }
      for (int i = 0; i < 50; ++i) {  // a sparse few in the free space the rays cross
        fd.points.xyz.insert(fd.points.xyz.end(), {1.0f + 0.03f * float(i), -0.9f + 0.036f * float(i), 0.1f + 0.01f * float(t)});
        fd.truth.push_back(label::ghostOf(1 - r));
      }
      big.append(std::move(fd), PoseSource::AsGiven);
    }
  return big;
}

TEST(ConnectLiveFilter, FramesKeepStreamingWhileTheFilterRunsInTheBackground) {
  // Asynchronous jobs, as in the window: a filter run in flight never holds the stream back
  // (it reads the binding's replica, not the shown session).
  const Session full = bigTeam();
  auto backend = makeBackend("osmesa", 320, 240);
  ViewerOptions o = options();
  o.synchronousJobs = false;
  Viewer v(*backend, o);
  auto feed = std::make_unique<FeedSource>(full);
  FeedSource& src = *feed;
  v.live().attach(std::move(feed), "live:test");
  v.live().tab.filterContinuously = true;
  v.live().tab.filterName = "occupancy";
  v.live().intakeInterval = 0;  // every window frame takes what is ready (no batching)
  v.frame({}, 1.0 / 30);
  std::size_t whileRunning = 0;
  while (src.release(1)) {
    v.simulateMotion(true);  // the subsample is drawn: window frames stay short
    const std::size_t before = v.session()->frames().size();
    whileRunning += v.busy() ? 1 : 0;
    v.frame({}, 1.0 / 30);
    EXPECT_EQ(v.session()->frames().size(), before + 1);  // appended this frame, filter running or not
  }
  v.frame({}, 1.0 / 30);
  EXPECT_EQ(v.session()->pointCount(), full.pointCount());
  EXPECT_GT(whileRunning, 0u) << "no window frame started while a filter run was in flight";
  // The throttled runs catch up once the stream stops.
  const Mask once = makeFilter("occupancy")->run(full);
  ASSERT_GT(removed(once), 0u);
  for (int i = 0; i < 300 && v.live().filteredFrames() < full.frames().size(); ++i) {
    v.waitForJobs();
    v.frame({}, 1.0 / 30);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_NE(v.filterMask(), nullptr);
  EXPECT_EQ(*v.filterMask(), once);
}

TEST(ConnectLiveFilter, IntakeIsBatchedAtTheIntakeInterval) {
  const Session full = guitest::teamSession();
  auto backend = makeBackend("osmesa", 320, 240);
  ViewerOptions o = options();
  o.synchronousJobs = false;  // a window: intake batched by the clock
  SteppedClock clock;         // the interval in clock time, however long a frame takes here
  Viewer v(*backend, o);
  auto feed = std::make_unique<FeedSource>(full);
  FeedSource& src = *feed;
  v.live().attach(std::move(feed), "live:test");
  v.live().intakeInterval = 0.3;
  v.live().useClock(&clock);
  src.release(2);
  v.frame({}, 1.0 / 30);
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.session()->frames().size(), 2u);  // the first intake is at once
  src.release(2);
  clock.t += 0.2;
  v.frame({}, 1.0 / 30);
  EXPECT_EQ(v.session()->frames().size(), 2u);  // waits in the source, not lost
  clock.t += 0.11;
  v.frame({}, 1.0 / 30);
  EXPECT_EQ(v.session()->frames().size(), 4u);
}

TEST(ConnectLiveFilter, AWindowAtRestWaitsNoLongerThanTheIntakeWhileFramesStream) {
  const Session full = guitest::teamSession();
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, options());
  EXPECT_TRUE(std::isinf(v.idleWaitSeconds()));  // nothing streams, nothing pending: asleep until an event
  v.live().intakeInterval = 0.1;
  v.live().attach(std::make_unique<FeedSource>(full), "live:test");
  v.frame({}, 1.0 / 30);
  ASSERT_NE(v.session(), nullptr);
  // (Waiting the quarter second, a frame streamed in showed up to 250 ms late, so a
  // window nobody touched showed the team at 4 updates a second.)
  EXPECT_DOUBLE_EQ(v.idleWaitSeconds(), 0.1);
}
