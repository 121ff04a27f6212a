// One-parameter sweeps: exact counts on a hand-built cloud, and monotone % filtered over k
// of the frequency filter on a seeded simulated team.
#include <gtest/gtest.h>

#include "core/analysis/ParameterSweep.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/PositionFilter.h"
#include "core/filters/VfaFilter.h"
#include "core/sim/TeamSimulator.h"
#include "FilterTestData.h"

using namespace ghostlab;
using Eigen::Vector3f;

TEST(AnalysisSweep, FrequencyKOnAHandBuiltCloud) {
  // Voxels (r = 1) holding 1, 2, 3 and 6 points: mean 3, population SD sqrt(3.5) = 1.871.
  std::vector<Vector3f> pts;
  auto put = [&](float x, int n) {
    for (int i = 0; i < n; ++i) pts.emplace_back(x + 0.5f, 0.5f, 0.5f);
  };
  put(0, 1);
  put(1, 2);
  put(2, 3);
  put(3, 6);
  Session s = test::cloudOf(pts);
  // Truth: the lone point and the pair are ghosts.
  LabelLayer truth;
  truth.codes.assign(pts.size(), label::kStatic);
  truth.codes[0] = truth.codes[1] = truth.codes[2] = label::ghostOf(1);
  FrequencyFilter f;
  f.params.resolution = 1.0f;
  // k = 0: remove V < 3 (the 1 and the 2); k = 0.5: V < 2.06 (1 and 2); k = 1: V < 1.13 (the 1);
  // k = 1.5: V < 0.19 (none).
  const auto pts0 = sweepParameter(s, f, "k", {0.0, 0.5, 1.0, 1.5}, truth);
  ASSERT_EQ(pts0.size(), 4u);
  const std::size_t removed[] = {3, 3, 1, 0};
  const std::size_t ghostsRemoved[] = {3, 3, 1, 0};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(pts0[i].counts.removed, removed[i]) << "k = " << pts0[i].value;
    EXPECT_EQ(pts0[i].counts.ghostsRemoved, ghostsRemoved[i]);
    EXPECT_EQ(pts0[i].counts.othersRemoved, 0u);
  }
  EXPECT_DOUBLE_EQ(pts0[2].value, 1.0);
  EXPECT_FLOAT_EQ(f.params.k, 0.5f);  // the base filter is left as it was
  EXPECT_THROW(sweepParameter(s, f, "half_angle_deg", {1.0}, truth), std::invalid_argument);
  EXPECT_THROW(parameterSetter(PositionFilter{}, "resolution"), std::invalid_argument);
  EXPECT_NO_THROW(parameterSetter(VfaFilter{}, "colour_fit.k"));
}

TEST(AnalysisSweep, EvenlySpacedValues) {
  EXPECT_EQ(evenlySpaced(0, 2, 5), (std::vector<double>{0, 0.5, 1, 1.5, 2}));
  EXPECT_EQ(evenlySpaced(3, 9, 1), (std::vector<double>{3}));
  EXPECT_THROW(evenlySpaced(0, 1, 0), std::invalid_argument);
}

TEST(AnalysisSweep, FrequencyKOnASimulatedTeamFiltersMonotonicallyLess) {
  sim::ScenarioSpec spec;
  spec.robots = {sim::teamRobot(0, SensorKind::DownLaser), sim::teamRobot(1, SensorKind::UpLaser),
                 sim::teamRobot(2, SensorKind::DownLaser)};
  spec.frameRate = 2.0;
  spec.maxFramesPerRobot = 20;
  const Session s = sim::simulate(spec, 7);
  ASSERT_TRUE(s.hasTruth());
  ASSERT_GT(s.truth().countGhosts(), 0u);
  const auto sweep = sweepParameter(s, FrequencyFilter{}, "k", evenlySpaced(0.0, 2.5, 11), s.truth());
  ASSERT_EQ(sweep.size(), 11u);
  // Larger k lowers the threshold mu - k sigma: never more points removed.
  for (std::size_t i = 1; i < sweep.size(); ++i) {
    EXPECT_LE(sweep[i].counts.removed, sweep[i - 1].counts.removed) << "k = " << sweep[i].value;
    EXPECT_LE(sweep[i].counts.ghostsRemoved, sweep[i - 1].counts.ghostsRemoved);
    EXPECT_LE(sweep[i].counts.othersRemoved, sweep[i - 1].counts.othersRemoved);
    EXPECT_LE(sweep[i].counts.filteredPct(), sweep[i - 1].counts.filteredPct());
  }
  // And not trivially: the ends differ.
  EXPECT_GT(sweep.front().counts.removed, sweep.back().counts.removed);
}
