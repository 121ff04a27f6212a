// The paper's headline result in shape (seed 2, Sec. V: cooperative mean error about
// 0.1 m against 0.35 m for robots alone) on mirror-team-hall: a 20 x 12 m building, a hall
// with pillars and a 1.5 m corridor with side rooms whose doors sit under a continuous
// sub-ceiling wall. The observer (mirror-a) edges along the hall's axis facing the corridor
// while the three mapping robots drive down it and into the rooms, as the paper's framework
// lets observers stay put while the others map around them.
// A robot alone matches each scan against its own partial map: in the corridor the
// cross-section is two parallel lines, and the coincident-cell count is highest when the
// scan slides back onto the part already mapped, so it lags and carries that offset into
// the rooms. Cooperating, the sightings place it along the corridor and the shared map is
// already built where it goes.
// Cooperating, only the observer's first pose is anchored (the other first scans are placed
// from sightings) and the team pose graph refines the sequential placement.
// Measured, first 10 stops of each robot (36 scans evaluated alone, 39 cooperating), mean
// position error alone / cooperative sequential / cooperative refined, odometry (m), and
// the cooperative heading error sequential -> refined (deg):
//   seed 1  0.372 / 0.146 / 0.101, odometry 0.377; heading 0.31 -> 0.47
//   seed 2  0.558 / 0.082 / 0.039, odometry 0.705; heading 0.32 -> 0.24
//   seed 3  0.475 / 0.137 / 0.056, odometry 0.394; heading 0.31 -> 0.22
// (the full 20 stops, as issue 23 reports: refined mean 0.066 m over seeds 1-5, 0.059 m over
// seeds 6-25). A factor of 2 and 0.2 m leave room for seeds and numerics; each seed's run
// takes a few seconds.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/mapping/CooperativeLocalizer.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"

using namespace ghostlab;

namespace {

Session hallSession(std::uint64_t seed) {
  sim::ScenarioSpec spec = io::loadScenario("mirror-team-hall");
  spec.maxFramesPerRobot = 10;  // the corridor and the first room stops: what tells the modes apart
  return sim::simulate(spec, seed);
}

LocalizationReport run(const Session& s, LocalizationMode m, Anchoring a = Anchoring::Observer) {
  LocalizationParams p;
  p.mode = m;
  p.anchoring = a;
  return localize(s, p);
}

class LocalizationMirrorTeamHall : public ::testing::TestWithParam<int> {};

}  // namespace

TEST_P(LocalizationMirrorTeamHall, CooperatingHalvesTheErrorOfRobotsAlone) {
  const Session s = hallSession(std::uint64_t(GetParam()));
  ASSERT_EQ(s.robots.size(), 4u);
  ASSERT_EQ(s.frames().size(), 40u);
  const LocalizationReport single = run(s, LocalizationMode::Single);
  const LocalizationReport coop = run(s, LocalizationMode::Cooperative);
  std::printf("seed %d, 10 stops: single %.3f m, sequential %.3f m, refined %.3f m, odometry %.3f m; heading %.2f -> %.2f deg\n",
              GetParam(), single.meanPositionError, coop.meanSequentialError, coop.meanPositionError,
              coop.meanOdometryError, coop.meanSequentialHeadingError * 57.2958, coop.meanHeadingError * 57.2958);
  ASSERT_TRUE(single.hasTruth);
  EXPECT_EQ(single.evaluated, 36u);
  // Cooperating, only the observer's first scan is anchored: the other three first scans
  // are placed (and scored) too.
  EXPECT_EQ(coop.evaluated, 39u);
  EXPECT_EQ(coop.anchoring, Anchoring::Observer);
  // The paper's shape: about 0.1 m cooperating, several times that alone.
  EXPECT_LT(coop.meanPositionError, 0.5 * single.meanPositionError);
  EXPECT_LT(coop.meanPositionError, 0.2);
  EXPECT_GT(single.meanPositionError, 0.25);
  // Single mode is robots alone: no sightings. Cooperating, some scans are placed by them.
  EXPECT_EQ(single.sightings, 0u);
  std::size_t bySighting = 0;
  for (const auto& sc : coop.scans)
    bySighting += sc.fix == PoseFix::Mutual || sc.fix == PoseFix::SeenBy || sc.fix == PoseFix::Seeing;
  EXPECT_GT(bySighting, 0u);
  EXPECT_GT(coop.mutualDetections, 0u);
}

// The team pose graph on the first 10 stops (40 scans): only the observer's first pose is
// known; the other first scans are placed by sightings. Measured on seed 2: sequential
// 0.082 m -> refined 0.039 m (heading 0.32 -> 0.24 deg), 1 round, about 1 s. The bound
// 0.08 m leaves a factor of 2 for numerics while staying under the paper's 0.1 m.
TEST(LocalizationMirrorTeamHallGraph, RefinementImprovesOnTheSequentialPlacementWithNoBorrowedTruth) {
  const Session s = hallSession(2);
  const LocalizationReport coop = run(s, LocalizationMode::Cooperative);
  ASSERT_TRUE(coop.refined);
  std::size_t anchors = 0;
  for (const auto& sc : coop.scans) anchors += sc.fix == PoseFix::Anchor;
  EXPECT_EQ(anchors, 1u);  // the observer's first pose alone
  // Every first scan of the others was placed from a sighting of the observer.
  for (const auto& sc : coop.scans)
    if (sc.stamp < 1 && sc.robot != 0) {
      EXPECT_TRUE(sc.fix == PoseFix::Mutual || sc.fix == PoseFix::SeenBy || sc.fix == PoseFix::Seeing) << sc.robot;
      EXPECT_LT(sc.sequentialPositionError, 0.1) << sc.robot;
    }
  std::printf("seed 2, 10 stops: sequential %.3f m, refined %.3f m (heading %.2f -> %.2f deg), %d rounds, %.2f s\n",
              coop.meanSequentialError, coop.meanPositionError, coop.meanSequentialHeadingError * 57.2958,
              coop.meanHeadingError * 57.2958, coop.refinement.rounds, coop.refinement.seconds);
  EXPECT_GE(coop.refinement.rounds, 1);
  EXPECT_LT(coop.meanPositionError, coop.meanSequentialError);
  EXPECT_LT(coop.meanPositionError, 0.08);
  std::size_t kinds[5] = {0, 0, 0, 0, 0};
  for (const auto& c : coop.refinement.graph.constraints) ++kinds[int(c.kind)];
  EXPECT_EQ(kinds[int(ConstraintKind::Odometry)], 36u);  // 4 robots x 9 steps
  EXPECT_GT(kinds[int(ConstraintKind::Mutual)], 0u);
  EXPECT_GT(kinds[int(ConstraintKind::ScanMatch)], 0u);

  // The old truth-anchored mode is still there, for comparison.
  const LocalizationReport borrowed = run(s, LocalizationMode::Cooperative, Anchoring::TruthStarts);
  EXPECT_EQ(borrowed.evaluated, 36u);
}

INSTANTIATE_TEST_SUITE_P(Seeds, LocalizationMirrorTeamHall, ::testing::Values(1, 2, 3));
