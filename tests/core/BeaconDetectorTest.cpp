// Beacon detection: bright returns at beacon height, clustered, give one sighting per beacon
// with the range and bearing of the beacon's axis; association names the team-mate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mapping/BeaconDetector.h"

using namespace ghostlab;

namespace {
/// Returns on the near half of a beacon cylinder (radius 0.05) centred at (cx, cy), seen
/// from the origin, at two heights, plus the intensities.
void addBeacon(std::vector<float>& xyz, std::vector<float>& in, double cx, double cy) {
  const double toObs = std::atan2(-cy, -cx);
  for (double z : {0.67, 0.72})
    for (int k = -3; k <= 3; ++k) {
      const double a = toObs + k * 0.35;  // +-60 deg about the direction to the observer
      xyz.insert(xyz.end(), {float(cx + 0.05 * std::cos(a)), float(cy + 0.05 * std::sin(a)), float(z)});
      in.push_back(1.0f);
    }
}
}  // namespace

TEST(BeaconDetector, FindsEachBeaconAndIgnoresDimLowAndNearReturns) {
  std::vector<float> xyz, in;
  addBeacon(xyz, in, 2.0, 1.0);
  addBeacon(xyz, in, -1.0, 2.5);
  // Distractors: a dim wall at beacon height, a bright return on the floor, a bright
  // return 0.3 m away (too near to tell from diffuse surfaces), a lone bright return.
  xyz.insert(xyz.end(), {3.0f, 0.0f, 0.70f, 0.1f, 3.0f, 0.0f, 0.2f, 0.2f, 0.70f, 0.0f, -3.0f, 0.70f});
  in.insert(in.end(), {0.3f, 1.0f, 1.0f, 1.0f});
  const auto s = detectBeacons(xyz.data(), in.data(), in.size(), 2, 12.5);
  ASSERT_EQ(s.size(), 2u);
  // Sorted by bearing: (2, 1) at 26.6 deg, then (-1, 2.5) at 111.8 deg.
  EXPECT_NEAR(s[0].bearing, std::atan2(1.0, 2.0), 0.005);
  EXPECT_NEAR(s[1].bearing, std::atan2(2.5, -1.0), 0.005);
  // The range is the axis's (the returns lie up to 5 cm nearer): within 1 cm.
  EXPECT_NEAR(s[0].range, std::hypot(2.0, 1.0), 0.01);
  EXPECT_NEAR(s[1].range, std::hypot(1.0, 2.5), 0.01);
  for (const Sighting& x : s) {
    EXPECT_EQ(x.observer, 2);
    EXPECT_EQ(x.target, -1);
    EXPECT_EQ(x.returns, 14u);
    EXPECT_DOUBLE_EQ(x.stamp, 12.5);
    EXPECT_NEAR(x.height, 0.695, 1e-6);
  }
  // A beacon at the wrong height fails the height check.
  BeaconDetectionParams high;
  high.beaconHeight = 1.0;
  EXPECT_TRUE(detectBeacons(xyz.data(), in.data(), in.size(), 2, 0, high).empty());
}

TEST(BeaconDetector, AssociationNamesTheNearestTeamMateWithinTheGate) {
  std::vector<Sighting> s(2);
  s[0].observer = s[1].observer = 0;
  s[0].range = 2.0;
  s[0].bearing = 0.0;         // beacon at (3, 1) from an observer at (1, 1) facing +x
  s[1].range = 1.0;
  s[1].bearing = M_PI / 2;    // beacon at (1, 2)
  const std::vector<Pose2> believed = {{1, 1, 0}, {3.3, 1.2, 0}, {0.5, 4.0, 0}, {1.1, 2.2, 0}};
  associateTargets(s, believed[0], believed, 0.5);
  EXPECT_EQ(s[0].target, 1);
  EXPECT_EQ(s[1].target, 3);
  // With a tight gate neither is explained.
  associateTargets(s, believed[0], believed, 0.1);
  EXPECT_EQ(s[0].target, -1);
  EXPECT_EQ(s[1].target, -1);
}

TEST(BeaconDetector, SightsNothingWhenEveryReturnIsBright) {
  // Intensities on a 0-255 scale pass the brightness test everywhere: a wall of 3000 returns
  // at beacon height is no beacon (and is not clustered point by point).
  std::vector<float> xyz, in;
  addBeacon(xyz, in, 2.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    xyz.insert(xyz.end(), {4.0f, -3.0f + 0.002f * float(i), 0.70f});
    in.push_back(180.0f);
  }
  EXPECT_TRUE(detectBeacons(xyz.data(), in.data(), in.size(), 0, 0).empty());
  BeaconDetectionParams wide;
  wide.maxReturns = 10000;  // allowed: one long bright cluster and the beacon
  EXPECT_EQ(detectBeacons(xyz.data(), in.data(), in.size(), 0, 0, wide).size(), 2u);
}
