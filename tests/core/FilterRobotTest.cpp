// Robot-based filters (position, direction, body) on hand-built two-robot sessions.
#include <gtest/gtest.h>

#include <cmath>

#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/PositionFilter.h"
#include "FilterTestData.h"

using namespace ghostlab;
using Eigen::Vector3f;

namespace {
// Robot 0 at the origin (sensor 0.4 m up) scans `pts` at t = 1; robot 1 has frames at t = 0
// and t = 2 at poses a and b, so its estimate at t = 1 is their midpoint.
Session twoRobots(const std::vector<Vector3f>& pts, const Pose2& a, const Pose2& b,
                  const Eigen::Matrix3d& cov = Eigen::Matrix3d::Zero()) {
  Session s = test::teamOf(2);
  test::addFrame(s, 1, 0.0, a, Eigen::Vector3d(a.x, a.y, 0.4), {}, {}, cov);
  test::addFrame(s, 0, 1.0, Pose2{}, Eigen::Vector3d(0, 0, 0.4), pts);
  test::addFrame(s, 1, 2.0, b, Eigen::Vector3d(b.x, b.y, 0.4), {}, {}, cov);
  return s;
}
}  // namespace

TEST(PositionFilter, RemovesPointsNearTheTeamMatesEstimatedPosition) {
  // Robot 1 is estimated at (2, 0) at t = 1 (midpoint of (1.5, 0) and (2.5, 0)). Sphere
  // centre height = (0.65 + 0.1) / 2 = 0.375; radius k sigma = 1.25 * 0.35355 = 0.4419.
  const std::vector<Vector3f> pts = {{2.0f, 0.0f, 0.375f}, {2.4f, 0.0f, 0.375f}, {2.45f, 0.0f, 0.375f},
                                     {2.0f, 0.0f, 0.0f}, {3.0f, 0.0f, 0.375f}};
  const Session s = twoRobots(pts, {1.5, 0, 0}, {2.5, 0, 0});
  PositionFilter f;
  EXPECT_EQ(f.run(s), (Mask{0, 0, 1, 0, 1}));
  f.params.sigma = 0.1f;  // radius 0.125
  EXPECT_EQ(f.run(s), (Mask{0, 1, 1, 1, 1}));
}

TEST(DirectionFilter, RemovesTheConeTowardsTheTeamMate) {
  // Sensor at (0, 0, 0.4); robot 1 at (2, 0) lifted to z = 0.375. ha = 10 deg.
  const std::vector<Vector3f> pts = {
      {1.0f, 0.15f, 0.4f},   // d = 0.15 <= 1 * tan 10 = 0.176: removed
      {1.0f, 0.2f, 0.4f},    // d = 0.2: kept
      {-1.0f, 0.0f, 0.4f},   // behind the apex: kept
      {2.3f, 0.0f, 0.37f},   // past the mate by 0.3 <= beyond 0.4: removed
      {3.0f, 0.0f, 0.37f}};  // a wall 1 m behind the mate: kept (beyond), removed if unbounded
  const Session s = twoRobots(pts, {2, 0, 0}, {2, 0, 0});
  DirectionFilter f;
  EXPECT_EQ(f.run(s), (Mask{0, 1, 1, 0, 1}));
  f.params.beyond = -1.0f;
  EXPECT_EQ(f.run(s), (Mask{0, 1, 1, 0, 0}));
  f.params.halfAngleDeg = 5.0f;  // tan 5 = 0.0875
  EXPECT_EQ(f.run(s), (Mask{1, 1, 1, 0, 0}));
}

TEST(BodyFilter, RemovesPointsInTheInflatedBodyAndMast) {
  // Robot 1 at (2, 0) heading 90 deg: its 0.5 x 0.5 body, grown by the 0.05 m margin, spans
  // |x - 2| <= 0.3, |y| <= 0.3, z in [0.03, 0.35]; the mast |x - 2|, |y| <= 0.11 up to 0.8.
  const std::vector<Vector3f> pts = {
      {2.2f, 0.0f, 0.2f},    // in the body
      {2.0f, 0.35f, 0.2f},   // 0.05 outside the grown body
      {2.1f, 0.0f, 0.01f},   // floor under the body: kept (floor gap)
      {2.0f, 0.0f, 0.7f},    // in the mast
      {2.0f, 0.2f, 0.7f},    // beside the mast
      {2.0f, 0.0f, 0.85f}};  // above the beacon
  const double q = M_PI / 2;
  Session s = twoRobots(pts, {2, 0, q}, {2, 0, q});
  BodyFilter f;
  EXPECT_EQ(f.run(s), (Mask{0, 1, 1, 0, 1, 1}));
  // With sigma_x = sigma_y = 0.1 m the box grows by k * 0.1 = 0.3 more on each side.
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(0, 0) = cov(1, 1) = 0.01;
  s = twoRobots(pts, {2, 0, q}, {2, 0, q}, cov);
  EXPECT_EQ(f.run(s), (Mask{0, 0, 1, 0, 0, 1}));
}

TEST(BodyFilter, UsesTheEstimatedPoseNotTheTruth) {
  Session s = test::teamOf(2);
  FrameData a;
  a.meta.robot = 1;
  a.meta.stamp = 0;
  a.meta.estimate = {2, 0, 0};
  a.meta.truth = Pose2{0, 2, 0};
  s.append(std::move(a), PoseSource::AsGiven);
  test::addFrame(s, 0, 0.0, Pose2{}, Eigen::Vector3d(0, 0, 0.4), {{2.0f, 0.0f, 0.2f}, {0.0f, 2.0f, 0.2f}});
  EXPECT_EQ(BodyFilter().run(s), (Mask{0, 1}));
}

TEST(BodyFilter, PlacesASightedMateAtItsBeacon) {
  // Robot 1 is estimated at (2, 0) with sigma 0.15 m, so its box grows by 0.45 m on every
  // side; it really stands at (2.3, 0), and robot 0's frame sees its body's near side and its
  // beacon (bright returns at 0.67-0.72 m around the mast's axis). Sighted, the box sits at the
  // beacon and grows by the margin and the sighting's 2 cm only (heading known): |x - 2.3|,
  // |y| <= 0.32.
  std::vector<Vector3f> pts = {
      {2.06f, -0.2f, 0.2f}, {2.06f, 0.0f, 0.2f}, {2.06f, 0.2f, 0.2f},  // the body's near side
      {2.0f, 0.6f, 0.2f},   // a wall beside it: inside the inflated box, outside the sighted one
      {1.6f, 0.0f, 0.2f}};  // a chair in front of it: likewise
  std::vector<float> intensity(pts.size(), 0.2f);
  for (double z : {0.67, 0.72})
    for (int k = -3; k <= 3; ++k) {
      const double a = M_PI + k * 0.35;  // the beacon's near half, facing the observer
      pts.emplace_back(float(2.3 + 0.05 * std::cos(a)), float(0.05 * std::sin(a)), float(z));
      intensity.push_back(1.0f);
    }
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(0, 0) = cov(1, 1) = 0.15 * 0.15;
  Session s = test::teamOf(2);
  s.robots[0].mount.translation() = Eigen::Vector3d(0, 0, 0.4);  // the sensor on robot 0's body
  test::addFrame(s, 1, 0.0, {2, 0, 0}, Eigen::Vector3d(2, 0, 0.4), {}, {}, cov);
  test::addFrame(s, 0, 1.0, Pose2{}, Eigen::Vector3d(0, 0, 0.4), pts, {}, Eigen::Matrix3d::Zero(), intensity);
  test::addFrame(s, 1, 2.0, {2, 0, 0}, Eigen::Vector3d(2, 0, 0.4), {}, {}, cov);
  BodyFilter f;
  Mask expected(pts.size(), 0);
  expected[3] = expected[4] = 1;
  EXPECT_EQ(f.run(s), expected);
  f.params.beacons = 0;  // the estimate's inflated box takes the wall and the chair too
  EXPECT_EQ(f.run(s), Mask(pts.size(), 0));
}

TEST(RobotFilters, IgnoreTheScanningRobotItself) {
  const Session s = twoRobots({{0.1f, 0.0f, 0.2f}}, {2, 0, 0}, {2, 0, 0});
  EXPECT_EQ(BodyFilter().run(s), (Mask{1}));
  EXPECT_EQ(PositionFilter().run(s), (Mask{1}));
}
