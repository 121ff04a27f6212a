// The occupancy filter's self-calibration: what it measures on sensors whose truth the
// simulator knows, and that it carves with single-plane lasers.
#include <gtest/gtest.h>

#include "core/filters/OccupancyCalibration.h"
#include "core/metrics/GhostCounts.h"
#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"

namespace ghostlab {
namespace {

Session member(std::uint64_t seed) { return sim::simulate(sim::drawFamily(seed).spec, seed); }

TEST(OccupancyCalibration, MeasuresTheLaserItsNoiseAndChoosesForScanPlanes) {
  // Family seed 12: four 2-D lasers tilted -30..+30 deg, range noise drawn 5-30 mm.
  const Session s = member(12);
  const OccupancyCalibration c = calibrateOccupancy(s, OccupancyParams{});
  EXPECT_DOUBLE_EQ(c.planarShare, 1.0);
  EXPECT_GT(c.rangeNoise, 0.005);
  EXPECT_LT(c.rangeNoise, 0.03);
  EXPECT_FLOAT_EQ(c.params.hit, 0.85f);
  EXPECT_EQ(c.params.hitsPerRobot, 1);
  EXPECT_GE(c.params.resolution, 0.04f);
  EXPECT_LE(c.params.resolution, 0.08f);
  EXPECT_GE(c.params.clearance, 2.0f * c.params.resolution);
  EXPECT_NE(c.describe().find("single scan planes"), std::string::npos);
}

TEST(OccupancyCalibration, StereoIsAnImage) {
  const Session s = member(11);
  const OccupancyCalibration c = calibrateOccupancy(s, OccupancyParams{});
  EXPECT_DOUBLE_EQ(c.planarShare, 0.0);
  EXPECT_FLOAT_EQ(c.params.hit, 2.0f);
}

TEST(OccupancyCalibration, CarvesWithSingleScanPlanes) {
  // Occupancy with the constants fitted to GhostLab's own lasers against the calibrated one
  // on the same tilted-laser team (measured: DA 83, SA 96, AA 89 calibrated; fixed AA 45).
  const Session s = member(12);
  OccupancyParams p;
  p.autoCalibrate = 1;
  const GhostCounts autoCounts = countGhosts(s.truth(), OccupancyFilter(p).run(s));
  const GhostCounts fixedCounts = countGhosts(s.truth(), OccupancyFilter().run(s));
  EXPECT_GT(autoCounts.da(), 80.0);
  EXPECT_GT(autoCounts.sa(), 90.0);
  EXPECT_GT(autoCounts.aa(), fixedCounts.aa() + 10.0);
}

}  // namespace
}  // namespace ghostlab
