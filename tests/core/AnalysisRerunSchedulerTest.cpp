// The debounced re-run scheduler with an injected clock: a change starts a run only after
// the pause, newer changes push it back and cancel a run already started.
#include <gtest/gtest.h>

#include "core/analysis/RerunScheduler.h"

using namespace ghostlab;

namespace {
class FakeClock : public Clock {
 public:
  double t = 100.0;
  double now() const override { return t; }
};
}  // namespace

TEST(AnalysisRerunScheduler, WaitsForThePauseAfterTheLastChange) {
  FakeClock clock;
  RerunScheduler s(clock, 0.5);
  EXPECT_FALSE(s.poll());  // nothing changed
  s.changed();
  EXPECT_TRUE(s.pending());
  EXPECT_DOUBLE_EQ(s.dueAt(), 100.5);
  clock.t = 100.4;
  EXPECT_FALSE(s.poll());
  s.changed();  // a newer change at 100.4 pushes the run to 100.9
  clock.t = 100.6;
  EXPECT_FALSE(s.poll());
  clock.t = 100.9;
  const auto t = s.poll();
  ASSERT_TRUE(t);
  EXPECT_EQ(t->generation, 2u);
  EXPECT_FALSE(s.pending());
  EXPECT_TRUE(s.running());
  EXPECT_FALSE(s.poll());  // started once
  EXPECT_TRUE(s.finish(*t));
  EXPECT_FALSE(s.running());
  EXPECT_EQ(s.started(), 1u);
  EXPECT_EQ(s.shown(), 1u);
  EXPECT_EQ(s.cancelled(), 0u);
}

TEST(AnalysisRerunScheduler, ANewerChangeCancelsTheRunningRun) {
  FakeClock clock;
  RerunScheduler s(clock, 0.25);
  s.changed();
  clock.t += 0.25;
  const auto first = s.poll();
  ASSERT_TRUE(first);
  EXPECT_FALSE(first->progress->cancelled());
  clock.t += 0.1;
  s.changed();  // while the first run is working
  EXPECT_TRUE(first->progress->cancelled());
  EXPECT_THROW(first->progress->step(0.5), Cancelled);  // the worker stops at its next step
  EXPECT_FALSE(s.running());
  clock.t += 0.2;
  EXPECT_FALSE(s.poll());  // still within the new pause
  clock.t += 0.05;
  const auto second = s.poll();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->generation, 2u);
  // The stale first run reports late: not shown. The second is.
  EXPECT_FALSE(s.finish(*first));
  EXPECT_TRUE(s.running());
  EXPECT_TRUE(s.finish(*second));
  EXPECT_EQ(s.started(), 2u);
  EXPECT_EQ(s.cancelled(), 1u);
  EXPECT_EQ(s.shown(), 1u);
}

TEST(AnalysisRerunScheduler, ZeroPauseRunsAtTheNextPoll) {
  FakeClock clock;
  RerunScheduler s(clock, 0.0);
  s.changed();
  EXPECT_TRUE(s.poll());
  EXPECT_THROW(RerunScheduler(clock, -1.0), std::invalid_argument);
}
