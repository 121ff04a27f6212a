// Pose constraints from beacon sightings (seed 2, Sec. II): the three cases against poses
// computed by hand, and the pairing of mutual detections.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/mapping/PoseLocus.h"
#include "core/mapping/Sighting.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace sighting_test {

using namespace ghostlab;

namespace {
constexpr double kDeg = M_PI / 180.0;

Sighting sight(int observer, int target, double range, double bearing, double stamp = 0) {
  Sighting s;
  s.observer = observer;
  s.target = target;
  s.range = range;
  s.bearing = bearing;
  s.stamp = stamp;
  return s;
}

/// The sighting `from` would make of `to`: range and bearing of to's centre.
Sighting trueSighting(const Pose2& from, const Pose2& to) {
  const Pose2 rel = from.between(to);
  return sight(0, 1, std::hypot(rel.x, rel.y), std::atan2(rel.y, rel.x));
}
}  // namespace

TEST(SightingLocus, ObserverSeesRobotFixesPositionLeavesHeadingFree) {
  // S at (1, 2) facing +y sees R 2 m straight ahead: R is at (1, 4), any heading.
  const PoseLocus l = locusFromSeenBy({1, 2, 90 * kDeg}, sight(0, 1, 2.0, 0.0));
  EXPECT_EQ(l.kind, PoseLocus::Kind::HeadingFree);
  for (double t : {-3.0, -1.0, 0.0, 0.5, 2.0}) {
    const Pose2 p = l.at(t);
    EXPECT_NEAR(p.x, 1.0, 1e-12);
    EXPECT_NEAR(p.y, 4.0, 1e-12);
    EXPECT_NEAR(p.theta, t, 1e-12);
  }
  // S at the origin facing +x sees R 3 m away on its left.
  const Pose2 q = locusFromSeenBy({0, 0, 0}, sight(0, 1, 3.0, 90 * kDeg)).at(0);
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 3.0, 1e-12);
}

TEST(SightingLocus, RobotSeesObserverPutsItOnACircleWithOneHeadingPerPoint) {
  // R sees S (at (2, 1)) 1.5 m away on its left (bearing +90 deg).
  const PoseLocus l = locusFromSeeing({2, 1, 0.3}, sight(1, 0, 1.5, 90 * kDeg));
  EXPECT_EQ(l.kind, PoseLocus::Kind::Circle);
  // t = 0: R east of S at (3.5, 1); S lies to R's -x, which is R's left when R faces +y.
  Pose2 p = l.at(0);
  EXPECT_NEAR(p.x, 3.5, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.theta, 90 * kDeg, 1e-12);
  // t = 90 deg: R north of S at (2, 2.5), S in its -y direction; -y is on the left of a
  // robot facing -x, so R's heading is 180 deg.
  p = l.at(90 * kDeg);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.y, 2.5, 1e-12);
  EXPECT_NEAR(std::abs(p.theta), M_PI, 1e-12);
  // Every point of the circle is 1.5 m from S.
  for (const Pose2& q : l.sample(10 * kDeg)) EXPECT_NEAR(std::hypot(q.x - 2, q.y - 1), 1.5, 1e-12);
  EXPECT_EQ(l.sample(10 * kDeg).size(), 36u);
}

TEST(SightingLocus, MutualSightingFixesTheRelativePose) {
  // S at (1, 1) facing +x sees R 2 m ahead; R sees S (2.1 m) on its left: R at
  // (1 + 2.05, 1) (mean range) facing +y.
  const PoseLocus l = locusFromMutual({1, 1, 0}, sight(0, 1, 2.0, 0.0), sight(1, 0, 2.1, 90 * kDeg));
  EXPECT_EQ(l.kind, PoseLocus::Kind::Fixed);
  const Pose2 p = l.at(1.234);
  EXPECT_NEAR(p.x, 3.05, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.theta, 90 * kDeg, 1e-12);
  EXPECT_EQ(l.sample(kDeg).size(), 1u);
}

TEST(SightingLocus, EveryCaseContainsTheTruePoseOfRandomPairs) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0, 8), ang(-M_PI, M_PI);
  for (int i = 0; i < 200; ++i) {
    const Pose2 s{pos(rng), pos(rng), ang(rng)}, r{pos(rng), pos(rng), ang(rng)};
    if (s.distanceTo(r) < 0.5) continue;
    const Sighting sr = trueSighting(s, r), rs = trueSighting(r, s);
    const Pose2 a = locusFromSeenBy(s, sr).at(r.theta);
    const Pose2 b = locusFromSeeing(s, rs).at(std::atan2(r.y - s.y, r.x - s.x));
    const Pose2 c = locusFromMutual(s, sr, rs).at(0);
    for (const Pose2& p : {a, b, c}) {
      EXPECT_NEAR(p.x, r.x, 1e-9);
      EXPECT_NEAR(p.y, r.y, 1e-9);
      EXPECT_NEAR(Pose2::wrapAngle(p.theta - r.theta), 0.0, 1e-9);
    }
  }
}

TEST(MutualDetection, PairsOnlySightingsThatAgreeInTimeAndRange) {
  std::vector<Sighting> s = {
      sight(0, 1, 2.00, 0.1, 10.0),  // 0: 0 sees 1
      sight(1, 0, 2.05, 2.0, 10.4),  // 1: 1 sees 0, agrees -> pairs with 0
      sight(2, 0, 3.00, 0.0, 10.0),  // 2: 2 sees 0, but 0 never sees 2
      sight(0, 3, 1.00, 0.0, 20.0),  // 3: 0 sees 3
      sight(3, 0, 1.50, 0.0, 20.0),  // 4: ranges disagree by 0.5 m -> no pair
      sight(1, 2, 2.00, 0.0, 30.0),  // 5: 1 sees 2
      sight(2, 1, 2.00, 0.0, 35.0),  // 6: 5 s later -> no pair
      sight(0, -1, 2.0, 0.0, 10.0),  // 7: unassociated beacon: ignored
  };
  const auto pairs = findMutualDetections(s, {1.0, 0.15});
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].first, 0u);
  EXPECT_EQ(pairs[0].second, 1u);
  // Looser checks admit the other two.
  EXPECT_EQ(findMutualDetections(s, {10.0, 1.0}).size(), 3u);
}

}  // namespace sighting_test
