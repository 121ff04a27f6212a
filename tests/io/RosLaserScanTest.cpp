// sensor_msgs/LaserScan as points: beams at their angles, invalid ranges dropped and counted,
// and a scan taken while the sensor moves de-skewed with the scan's own time increment.
#include <gtest/gtest.h>

#include <cmath>

#include "io/ros/LaserScanPoints.h"

using namespace ghostlab;
using namespace ghostlab::io;

namespace {
LaserScanData fan(std::vector<float> ranges) {
  LaserScanData s;
  s.angleMin = float(-M_PI / 2);
  s.angleIncrement = float(M_PI / 2);  // -90, 0, +90 deg, ...
  s.angleMax = s.angleMin + s.angleIncrement * float(ranges.size() - 1);
  s.rangeMin = 0.1f;
  s.rangeMax = 10.0f;
  s.ranges = std::move(ranges);
  return s;
}
}  // namespace

TEST(RosLaserScan, BeamsLieInTheScanPlaneAtTheirAngles) {
  LaserScanData s = fan({1.0f, 2.0f, 3.0f});
  s.intensities = {10, 20, 30};
  const ScanPoints p = laserScanPoints(s, 5.0);
  ASSERT_EQ(p.points.size(), 3u);
  EXPECT_EQ(p.droppedRanges, 0u);
  EXPECT_NEAR(p.points.xyz[0], 0.0, 1e-6);   // -90 deg: (0, -1)
  EXPECT_NEAR(p.points.xyz[1], -1.0, 1e-6);
  EXPECT_NEAR(p.points.xyz[3], 2.0, 1e-6);   // straight ahead
  EXPECT_NEAR(p.points.xyz[4], 0.0, 1e-6);
  EXPECT_NEAR(p.points.xyz[7], 3.0, 1e-6);   // +90 deg: (0, 3)
  for (int i = 0; i < 3; ++i) EXPECT_EQ(p.points.xyz[3 * i + 2], 0.0f);
  EXPECT_EQ(p.points.intensity, (std::vector<float>{10, 20, 30}));
}

TEST(RosLaserScan, NanInfAndOutOfRangeBeamsAreDroppedAndCounted) {
  LaserScanData s = fan({NAN, INFINITY, -INFINITY, 0.05f, 10.5f, 4.0f, 10.0f, 0.1f});
  s.intensities = {1, 2, 3, 4, 5, 6, 7, 8};
  const ScanPoints p = laserScanPoints(s, 0.0);
  EXPECT_EQ(p.droppedRanges, 5u);  // NaN, +inf, -inf, under range_min, over range_max
  ASSERT_EQ(p.points.size(), 3u);  // 4.0 and both limits, which are valid ranges
  EXPECT_EQ(p.points.intensity, (std::vector<float>{6, 7, 8}));
}

TEST(RosLaserScan, IntensitiesOfTheWrongLengthAreRefused) {
  LaserScanData s = fan({1, 2, 3});
  s.intensities = {1, 2};
  try {
    laserScanPoints(s, 0.0);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("2 intensities for 3 ranges"), std::string::npos) << e.what();
  }
}

TEST(RosLaserScan, AScanTakenWhileMovingIsDeskewedWithItsTimeIncrement) {
  // The sensor drives +x at 2 m/s; beam i fires at stamp + i * 0.05 s. Every beam sees a wall
  // at world x = 5 straight ahead (the beams all point forward here: a zero angle increment).
  LaserScanData s;
  s.angleMin = 0;
  s.angleIncrement = 0;
  s.timeIncrement = 0.05f;
  s.rangeMin = 0.1f;
  s.rangeMax = 20;
  const double stamp = 10.0;
  for (int i = 0; i < 5; ++i) s.ranges.push_back(float(5.0 - 2.0 * 0.05 * i));  // the range shrinks as it nears
  auto at = [&](double t, Eigen::Isometry3d& w) {
    w = Eigen::Isometry3d::Identity();
    w.translation().x() = 2.0 * (t - stamp);
    return true;
  };
  const ScanPoints moving = laserScanPoints(s, stamp, at);
  const ScanPoints raw = laserScanPoints(s, stamp);
  ASSERT_EQ(moving.points.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_NEAR(moving.points.xyz[3 * i], 5.0, 1e-5) << i;  // the wall, seen from the pose at the stamp
    EXPECT_NEAR(raw.points.xyz[3 * i], 5.0 - 0.1 * i, 1e-5) << i;  // not de-skewed: the wall smeared
  }
}
