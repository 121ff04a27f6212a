#include <gtest/gtest.h>

#include <numeric>
#include <set>

#include "ui/lod/LodSampler.h"

using namespace ghostlab::ui;

namespace {
std::vector<std::uint32_t> iota(std::size_t n, std::uint32_t first = 0) {
  std::vector<std::uint32_t> v(n);
  std::iota(v.begin(), v.end(), first);
  return v;
}
}  // namespace

TEST(LodSampler, FitsWhenBudgetCoversAll) {
  const auto v = iota(1000);
  EXPECT_EQ(stratifiedSample(v, 1000), v);
  EXPECT_EQ(stratifiedSample(v, 5000), v);
  EXPECT_TRUE(stratifiedSample(v, 0).empty());
}

TEST(LodSampler, EveryPointSampledWithoutItsListIsTheSameSample) {
  for (std::size_t n : {0u, 1u, 7u, 1000u, 123457u})
    for (std::size_t budget : {0u, 1u, 5u, 999u, 20000u, 200000u})
      EXPECT_EQ(stratifiedSampleOfAll(n, budget), stratifiedSample(iota(n), budget)) << n << " " << budget;
}

TEST(LodSampler, OnePointFromEachStratumInOrder) {
  // 1000 drawn indices (every 3rd point), budget 100: strata of exactly 10.
  std::vector<std::uint32_t> drawn;
  for (std::uint32_t i = 0; i < 3000; i += 3) drawn.push_back(i);
  const auto s = stratifiedSample(drawn, 100);
  ASSERT_EQ(s.size(), 100u);
  for (std::size_t k = 0; k < s.size(); ++k) {
    // The pick of stratum k is one of drawn[10k .. 10k+9].
    EXPECT_GE(s[k], drawn[10 * k]);
    EXPECT_LE(s[k], drawn[10 * k + 9]);
    EXPECT_EQ(s[k] % 3, 0u);  // only drawn points are chosen
  }
  EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
}

TEST(LodSampler, UnevenStrataStillCoverTheList) {
  const auto drawn = iota(1001);
  const auto s = stratifiedSample(drawn, 7);
  ASSERT_EQ(s.size(), 7u);
  // Stratum k = [k*1001/7, (k+1)*1001/7) = [143k, 143(k+1)).
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_GE(s[k], 143 * k);
    EXPECT_LT(s[k], 143 * (k + 1));
  }
}

TEST(LodSampler, DeterministicAndNotARegularStride) {
  const auto drawn = iota(100000);
  const auto a = stratifiedSample(drawn, 1000);
  EXPECT_EQ(a, stratifiedSample(drawn, 1000));
  // A stride sampler would pick the same offset in every stratum; the hash spreads them.
  std::set<std::uint32_t> offsets;
  for (std::size_t k = 0; k < a.size(); ++k) offsets.insert(a[k] - std::uint32_t(100 * k));
  EXPECT_GT(offsets.size(), 60u);  // 100 possible offsets, 1000 draws: nearly all appear
}

TEST(FrameCostModel, BudgetFromTheMeasuredModel) {
  const FrameCostModel m;  // 30 ms + 0.37 us a point
  // 10 frames/s = 100 ms: (100 - 30) ms / 0.37 us = 189189 points.
  EXPECT_EQ(m.budget(100.0), 189189u);
  EXPECT_NEAR(m.predictMs(2300000), 30 + 851, 1e-9);
  EXPECT_EQ(m.budget(20.0, 5000), 5000u);  // target below the base cost: the floor
}

TEST(FrameCostModel, ObservationMovesPerPointCost) {
  FrameCostModel m(30, 0.37);
  m.observe(30 + 100000 * 0.74e-3, 100000);  // a machine twice as slow per point
  EXPECT_NEAR(m.usPerPoint(), 0.7 * 0.37 + 0.3 * 0.74, 1e-12);
  const double before = m.usPerPoint();
  m.observe(500, 1000);  // too few points to say anything
  EXPECT_EQ(m.usPerPoint(), before);
  m.observe(30 + 100000 * 10 * before * 1e-3, 100000);  // a frame ten times off: a load spike
  EXPECT_NEAR(m.usPerPoint(), 1.1 * before, 1e-12);
}

TEST(NextStepPoints, AimsAtTheTargetWithinLimits) {
  // 100 k points in 30 + 40 ms: 50 ms is half the spare time, so half the points.
  EXPECT_EQ(nextStepPoints(100000, 70, 30, 50, 1000), 50000u);
  // A frame far too slow shrinks the step by three quarters at most.
  EXPECT_EQ(nextStepPoints(100000, 1000, 30, 50, 1000), 25000u);
  // A fast frame grows it by a fifth at most, also when the frame cost no more than its base.
  EXPECT_EQ(nextStepPoints(100000, 35, 30, 50, 1000), 120000u);
  EXPECT_EQ(nextStepPoints(100000, 20, 30, 50, 1000), 120000u);
  EXPECT_EQ(nextStepPoints(2000, 1000, 30, 50, 1000), 1000u);  // never below the floor
  // A base of 60 ms, over the target: the 80 ms step's 1250 points a ms give 62 500 for 50 ms
  // (it grew to 120 000 before), and a 40 ms step grows by a fifth at most.
  EXPECT_EQ(nextStepPoints(100000, 80, 60, 50, 1000), 62500u);
  EXPECT_EQ(nextStepPoints(100000, 40, 60, 50, 1000), 120000u);
}

TEST(LodSwitch, CoarseWhileMovingFullAtRest) {
  LodSwitch s(2);
  EXPECT_FALSE(s.coarse());  // at rest at start
  s.frame(true);
  EXPECT_TRUE(s.coarse());
  s.frame(false);
  EXPECT_TRUE(s.coarse());  // one still frame is not yet rest
  s.frame(false);
  EXPECT_FALSE(s.coarse());
  s.frame(true);
  EXPECT_TRUE(s.coarse());
}

// A live intake's motion frames: every other one re-made its copy and took twice as long
// a point. The budget must fit the dear frames into the target, not the cheap ones.
TEST(MotionCostModel, FrequentRefillsSizeTheBudgetForTheRefilledFrames) {
  MotionCostModel m;
  for (int k = 0; k < 40; ++k) {
    m.observe(30 + 0.1 * 300, 300000, false);  // 0.1 us a point from the kept copy
    m.observe(30 + 0.2 * 300, 300000, true);   // 0.2 us a point when refilled
  }
  EXPECT_TRUE(m.refillsOften());
  EXPECT_NEAR(m.kept().usPerPoint(), 0.1, 1e-3);
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.2, 1e-3);
  // (60 - 30) ms at 0.2 us a point, not at 0.1.
  EXPECT_NEAR(double(m.budget(60, 60)), 150000.0, 1000.0);
  EXPECT_LE(30 + m.refilledUsPerPoint() * double(m.budget(60, 60)) * 1e-3, 60.0 + 1e-6);
  // Refilled frames aimed lower: (50 - 30) ms at 0.2 us a point; the kept copy's budget
  // for 60 ms is larger and does not count while refills are frequent.
  EXPECT_NEAR(double(m.budget(60, 50)), 100000.0, 1000.0);
}

// An orbit refills its copy on its first frame only: the kept copy's cost sizes it.
TEST(MotionCostModel, AnOrbitRefillingOnceKeepsTheKeptCopysBudget) {
  MotionCostModel m;
  m.observe(30 + 0.2 * 300, 300000, true);
  for (int k = 0; k < 40; ++k) m.observe(30 + 0.1 * 300, 300000, false);
  EXPECT_FALSE(m.refillsOften());
  EXPECT_NEAR(double(m.budget(60, 60)), 300000.0, 3000.0);
  EXPECT_NEAR(double(m.budget(60, 50)), 300000.0, 3000.0);  // (the refilled frames' target does not count)
  // Two refills among the last eight frames make it careful again.
  m.observe(30 + 0.2 * 300, 300000, true);
  EXPECT_FALSE(m.refillsOften());
  m.observe(30 + 0.2 * 300, 300000, true);
  EXPECT_TRUE(m.refillsOften());
  EXPECT_LT(m.budget(60, 60), 300000u);
}

// Refilled frames slowed by what else runs (a filter beside a live stream) size the
// budget while two of them are among the last 8 refilled frames: the budget bounds the
// worst frame, not the mean. One alone (a first upload onto fresh memory) does not.
TEST(MotionCostModel, TheSecondDearestOfTheLastEightRefilledFramesSizesTheBudget) {
  MotionCostModel m;
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.37, 1e-9);  // the plain-VTK model until two are seen
  m.observe(30 + 0.9 * 100, 100000, true);         // a first upload, 0.9 us a point
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.37, 1e-9);
  for (int k = 0; k < 40; ++k) m.observe(30 + 0.05 * 300, 300000, false);  // the kept copy: 600 K in 60 ms
  for (int k = 0; k < 8; ++k) m.observe(30 + 0.1 * 300, 300000, true);
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.1, 1e-9);  // the upload is out of the last 8
  EXPECT_NEAR(double(m.budget(60, 60)), 300000.0, 1000.0);
  m.observe(30 + 0.3 * 200, 200000, true);  // 0.3 us a point, once: not trusted alone
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.1, 1e-9);
  m.observe(30 + 0.25 * 200, 200000, true);  // twice: the second dearest is 0.25
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.25, 1e-9);
  EXPECT_NEAR(double(m.budget(60, 60)), 120000.0, 1000.0);
  EXPECT_NEAR(double(m.refilledBudget(60)), 120000.0, 1000.0);
  for (int k = 0; k < 6; ++k) m.observe(30 + 0.1 * 300, 300000, true);
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.25, 1e-9);  // both still among the last 8
  m.observe(30 + 0.1 * 300, 300000, true);
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.1, 1e-9);  // the first gone: 0.25 alone is not trusted
  // Frames too small to say anything, or cheaper than the frame's own cost, teach nothing.
  m.observe(500, 1000, true);
  m.observe(10, 300000, true);
  EXPECT_NEAR(m.refilledUsPerPoint(), 0.1, 1e-9);
}
