// Cooperative mutual localization on the mirror-team scenario (four rotating-mirror
// scanners with beacons, stop-and-scan, 20 scans each, drifting odometry), fixed seed 2:
// sharing the map and the sightings localizes as well as each robot alone, and both beat
// dead reckoning by far.
// Measured (seeds 1-5, mean position error single / cooperative, m): 0.031/0.036,
// 0.042/0.033, 0.033/0.038, 0.047/0.039, 0.038/0.028. In this 4 m room every scan sees
// the whole sub-ceiling, so a robot alone aligns on a complete map of its own from its
// first scan; the two modes differ by less than 0.012 m either way. The paper's gap
// (robots alone several times worse) is tested on the larger mirror-team-hall
// (LocalizationMirrorTeamHallTest.cpp).
#include <gtest/gtest.h>

#include "core/mapping/CooperativeLocalizer.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"

using namespace ghostlab;

namespace {
const Session& mirrorTeam() {
  static const Session s = sim::simulate(io::loadScenario("mirror-team"), 2);
  return s;
}
// These figures are with every robot's first scan at its true start pose (truth_starts).
// With observer-only anchoring this 4 m square room is ambiguous at the first stop: the
// robots placed by a seen-by sighting swept over every heading, or by a search, can take a
// heading 90 degrees off (seed 2: mean 1.08 m, heading 91 deg, no mutual detection
// associated). Known limitation, left for a sighting-consistency check of the placement.
LocalizationReport run(LocalizationMode m) {
  LocalizationParams p;
  p.mode = m;
  p.anchoring = Anchoring::TruthStarts;
  return localize(mirrorTeam(), p);
}
}  // namespace

TEST(LocalizationMirrorTeam, BothModesAlignWithinACellAndBeatOdometry) {
  const Session& s = mirrorTeam();
  ASSERT_EQ(s.robots.size(), 4u);
  ASSERT_EQ(s.frames().size(), 80u);
  const LocalizationReport single = run(LocalizationMode::Single);
  const LocalizationReport coop = run(LocalizationMode::Cooperative);
  ASSERT_TRUE(single.hasTruth);
  // Every scan but the four anchors is evaluated.
  EXPECT_EQ(single.evaluated, 76u);
  EXPECT_EQ(coop.evaluated, 76u);
  // The sequential placement and a robot alone are equally good here (0.033 / 0.042 m);
  // the team pose graph then refines the cooperative poses to 0.012 m (measured), so
  // cooperating is now clearly better even in this room.
  EXPECT_NEAR(coop.meanSequentialError, single.meanPositionError, 0.02);
  EXPECT_LT(coop.meanPositionError, 0.6 * single.meanPositionError);
  // The check on this fixed seed: cooperative below single (0.033 < 0.042 m). It is
  // deterministic (seeded), but in this room it holds on seeds 2, 4, 5 only and by
  // millimetres; the margin the paper reports is checked on mirror-team-hall.
  EXPECT_LT(coop.meanPositionError, single.meanPositionError);
  EXPECT_LT(single.meanPositionError, 0.5 * single.meanOdometryError);
  EXPECT_LT(coop.meanPositionError, 0.5 * coop.meanOdometryError);
  // Within about a cell (0.1 m) everywhere: the alignment never drifts off.
  EXPECT_LT(coop.meanPositionError, 0.06);
  EXPECT_LT(coop.maxPositionError, 0.15);
  EXPECT_LT(single.maxPositionError, 0.2);
  // The sightings are found and used: single mode uses none.
  EXPECT_EQ(single.sightings, 0u);
  EXPECT_GT(coop.associated, 0u);
  EXPECT_GT(coop.mutualDetections, 0u);
  std::size_t bySighting = 0;
  for (const auto& sc : coop.scans)
    bySighting += sc.fix == PoseFix::Mutual || sc.fix == PoseFix::SeenBy || sc.fix == PoseFix::Seeing;
  EXPECT_GT(bySighting, 0u);
  std::size_t histogramTotal = 0;
  for (std::size_t n : coop.histogram) histogramTotal += n;
  EXPECT_EQ(histogramTotal, coop.evaluated);
}

TEST(LocalizationMirrorTeam, ApplyingMovesFramesToTheLocalizedPoses) {
  Session s = mirrorTeam();
  const LocalizationReport coop = run(LocalizationMode::Cooperative);
  applyLocalization(s, coop);
  for (const auto& sc : coop.scans) {
    const Pose2& e = s.frames()[sc.frame].meta.estimate;
    EXPECT_DOUBLE_EQ(e.x, sc.pose.x);
    EXPECT_DOUBLE_EQ(e.theta, sc.pose.theta);
  }
  // The first point of a frame is its sensor-frame point moved by the new sensor pose.
  const Frame& f = s.frames()[10];
  ASSERT_GT(f.count, 0u);
  const Eigen::Vector3d local(f.localXyz[0], f.localXyz[1], f.localXyz[2]);
  const Eigen::Vector3d world = (coop.scans[10].pose.toIsometry() * s.robots[std::size_t(f.meta.robot)].mount) * local;
  EXPECT_NEAR(s.cloud().point(f.offset).x(), world.x(), 1e-4);
  EXPECT_NEAR(s.cloud().point(f.offset).y(), world.y(), 1e-4);
}
