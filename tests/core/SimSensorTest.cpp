// Sensor models against hand-computed points: laser tilt and field, stereo field of view,
// texture and depth noise, the rotating-mirror equations; beacons return high intensity.
#include <gtest/gtest.h>

#include <cmath>

#include "core/sim/LaserScanner.h"
#include "core/sim/MirrorScanner.h"
#include "core/sim/StereoCamera.h"
#include "core/sim/TeamSimulator.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace sim_sensor_test {

using namespace ghostlab;
using namespace ghostlab::sim;

namespace {

constexpr double kDeg = M_PI / 180.0;

/// An empty default-size room (no obstacles) with one robot standing at (x, y) facing +x,
/// taking one frame.
ScenarioSpec lonelyRobot(SensorKind kind, double x = 2.0, double y = 2.0) {
  ScenarioSpec s;
  s.room.obstacles.clear();
  s.robots = {teamRobot(0, kind)};
  s.robots[0].waypoints = {{x, y}, {x + 0.5, y}};
  s.track.kind = TrackKind::Waypoints;
  s.track.stopAndScan = true;
  s.maxFramesPerRobot = 1;
  s.robots[0].sensor.laser.rangeNoise = 0;
  s.robots[0].sensor.mirror.rangeNoise = 0;
  return s;
}

Eigen::Vector3d pointOf(const Frame& f, std::size_t i) {
  return {f.localXyz[3 * i], f.localXyz[3 * i + 1], f.localXyz[3 * i + 2]};
}

}  // namespace

TEST(SimSensor, DownLaserCentralBeamMeetsTheFloorWhereTheTiltSays) {
  // 0.45 m up, 0.2 m ahead, -12 deg: the floor 2.117 m ahead of the sensor.
  ScenarioSpec spec = lonelyRobot(SensorKind::DownLaser, 1.0);
  const Session s = simulate(spec, 1);
  ASSERT_EQ(s.frames().size(), 1u);
  const Frame& f = s.frames()[0];
  ASSERT_EQ(f.count, 181u);  // 180 deg at 1 deg, every beam meets the closed room
  const double r = 0.45 / std::sin(12 * kDeg);
  const Eigen::Vector3d centre = pointOf(f, 90);
  EXPECT_NEAR(centre.x(), r, 1e-5);
  EXPECT_NEAR(centre.y(), 0.0, 1e-6);
  EXPECT_NEAR(centre.z(), 0.0, 1e-6);
  // In the world, with the true sensor pose (the fused cloud uses the filter's estimate).
  const Eigen::Isometry3d sensor = f.meta.truth->toIsometry() * s.robots[0].mount;
  const Eigen::Vector3d w = sensor * centre;
  EXPECT_NEAR(w.x(), 1.0 + 0.2 + 0.45 / std::tan(12 * kDeg), 1e-5);
  EXPECT_NEAR(w.y(), 2.0, 1e-5);
  EXPECT_NEAR(w.z(), 0.0, 1e-5);
  // The fan spans -90 .. +90 deg in the scan plane (z = 0 in the sensor frame).
  for (std::size_t i = 0; i < f.count; ++i) EXPECT_NEAR(pointOf(f, i).z(), 0.0, 1e-6);
  EXPECT_NEAR(std::atan2(pointOf(f, 0).y(), pointOf(f, 0).x()), -90 * kDeg, 1e-6);
  EXPECT_NEAR(std::atan2(pointOf(f, 180).y(), pointOf(f, 180).x()), 90 * kDeg, 1e-6);
}

TEST(SimSensor, UpLaserCentralBeamMeetsTheFarWallAtTheTiltedHeight) {
  ScenarioSpec spec = lonelyRobot(SensorKind::UpLaser);  // +20 deg
  spec.robots[0].sensor.laser.stepDeg = 0.5;
  const Session s = simulate(spec, 1);
  const Frame& f = s.frames()[0];
  ASSERT_EQ(f.count, 361u);
  const double run = 4.0 - 2.2;
  EXPECT_NEAR(pointOf(f, 180).x(), run / std::cos(20 * kDeg), 1e-5);
  const Eigen::Vector3d w = f.meta.truth->toIsometry() * s.robots[0].mount * pointOf(f, 180);
  EXPECT_NEAR(w.z(), 0.45 + run * std::tan(20 * kDeg), 1e-5);
  EXPECT_NEAR(w.x(), 4.0, 1e-5);
}

TEST(SimSensor, LaserIntensityIsTheSurfaceReflectance) {
  ScenarioSpec spec = lonelyRobot(SensorKind::UpLaser);
  spec.room.walls.reflectance = 0.45f;
  const Session s = simulate(spec, 1);
  // The centre beam meets the wall x = 4.
  EXPECT_FLOAT_EQ(s.cloud().intensity[90], 0.45f);
}

TEST(SimSensor, StereoFieldOfViewAndGrid) {
  StereoSpec st;
  st.hfovDeg = 66;
  st.columns = 40;
  st.rows = 30;
  EXPECT_NEAR(stereoVerticalFovDeg(st), 2 * std::atan(std::tan(33 * kDeg) * 0.75) / kDeg, 1e-9);
  // Corner rays sit half a cell inside the field.
  const Eigen::Vector3d first = stereoRay(st, 0, 0);
  EXPECT_DOUBLE_EQ(first.x(), 1.0);
  EXPECT_NEAR(first.y(), std::tan(33 * kDeg) * (39.0 / 40.0), 1e-12);  // left is +y
  EXPECT_NEAR(first.z(), std::tan(33 * kDeg) * 0.75 * (29.0 / 30.0), 1e-12);  // top is +z

  ScenarioSpec spec = lonelyRobot(SensorKind::Stereo);
  spec.robots[0].sensor.stereo = st;
  const Session s = simulate(spec, 3);
  const Frame& f = s.frames()[0];
  ASSERT_GT(f.count, 100u);
  const double vhalf = 0.5 * stereoVerticalFovDeg(st) * kDeg;
  for (std::size_t i = 0; i < f.count; ++i) {
    const Eigen::Vector3d p = pointOf(f, i);
    EXPECT_GT(p.x(), 0.0);
    EXPECT_LE(std::abs(std::atan2(p.y(), p.x())), 33 * kDeg + 1e-6);
    EXPECT_LE(std::abs(std::atan2(p.z(), p.x())), vhalf + 1e-6);
  }
  EXPECT_TRUE(s.frames()[0].count == s.pointCount());
}

TEST(SimSensor, StereoSeesOnlyTexture) {
  ScenarioSpec spec = lonelyRobot(SensorKind::Stereo);
  spec.room.walls.texture = spec.room.floor.texture = spec.room.ceiling.texture = TextureKind::Plain;
  EXPECT_EQ(simulate(spec, 3).pointCount(), 0u);
  spec.room.walls.texture = spec.room.floor.texture = spec.room.ceiling.texture = TextureKind::Checker;
  const auto n = spec.robots[0].sensor.stereo.columns * spec.robots[0].sensor.stereo.rows;
  EXPECT_EQ(simulate(spec, 3).pointCount(), std::size_t(n));  // textured everywhere: every ray
}

TEST(SimSensor, StereoDepthNoiseGrowsWithRangeSquared) {
  auto depthStd = [](double x, double wallDepth) {
    ScenarioSpec spec = lonelyRobot(SensorKind::Stereo, x);
    RobotSpec& r = spec.robots[0];
    r.sensor.pitchDeg = 0;
    r.sensor.stereo.columns = 40;
    r.sensor.stereo.rows = 30;
    r.sensor.stereo.hfovDeg = 20;  // narrow, so every ray meets the wall x = 4
    r.sensor.stereo.depthNoise = 0.01;
    spec.room.walls.texture = TextureKind::Checker;
    const Session s = simulate(spec, 5);
    const Frame& f = s.frames()[0];
    EXPECT_EQ(f.count, 1200u);
    double sum = 0, sum2 = 0;
    for (std::size_t i = 0; i < f.count; ++i) {
      const double e = f.localXyz[3 * i] - wallDepth;
      sum += e;
      sum2 += e * e;
    }
    const double m = sum / double(f.count);
    return std::sqrt(sum2 / double(f.count) - m * m);
  };
  // Sensor 0.2 m ahead of the body centre: depths 1.0 m and 3.0 m to the wall.
  const double nearStd = depthStd(2.8, 1.0), farStd = depthStd(0.8, 3.0);
  // sigma = 0.01 z^2; the clamp at 3 sigma trims the std by 1.4 %; 1200 samples give
  // about 2 % sampling error: 10 % tolerance.
  EXPECT_NEAR(nearStd, 0.01 * 1.0, 0.001);
  EXPECT_NEAR(farStd, 0.01 * 9.0, 0.009);
}

TEST(SimSensor, MirrorEquationsMatchHandComputedPoints) {
  const double d = 0.1;
  // Mirror level: the plain fan.
  Eigen::Vector3d p = mirrorPoint(2.0, 30 * kDeg, 0.0, d);
  EXPECT_NEAR(p.x(), 2.0 * std::cos(30 * kDeg), 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
  // Mirror at 90 deg: straight up, d ahead of the scanner.
  p = mirrorPoint(2.0, 0.0, 90 * kDeg, d);
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
  EXPECT_NEAR(p.y(), 0.0, 1e-12);
  EXPECT_NEAR(p.z(), 1.9, 1e-12);
  // r = 1, t = 30, f = 45: a = cos 30 - 0.1 = 0.766025; a cos 45 = 0.541662; x = a cos 45 + 0.1, z = a sin 45.
  p = mirrorPoint(1.0, 30 * kDeg, 45 * kDeg, d);
  EXPECT_NEAR(p.x(), 0.641662, 1e-6);
  EXPECT_NEAR(p.y(), 0.5, 1e-12);
  EXPECT_NEAR(p.z(), 0.541662, 1e-6);
  // The ray the simulator casts reproduces the equations at every range.
  Eigen::Vector3d o, dir;
  mirrorRay(-40 * kDeg, 65 * kDeg, d, o, dir);
  EXPECT_NEAR(dir.norm(), 1.0, 1e-12);
  for (double r : {0.5, 1.7, 4.2})
    EXPECT_LT((o + r * dir - mirrorPoint(r, -40 * kDeg, 65 * kDeg, d)).norm(), 1e-12);
}

TEST(SimSensor, MirrorScanHitsCeilingAndWallWhereTheGeometrySays) {
  ScenarioSpec spec = lonelyRobot(SensorKind::MirrorLaser);  // scanner 0.25 m up, 0.15 ahead
  const MirrorSpec& m = spec.robots[0].sensor.mirror;       // f -10..90 by 2, t by 1
  ASSERT_EQ(mirrorAngleCount(m), 51);
  ASSERT_EQ(mirrorBearingCount(m), 181);
  const Session s = simulate(spec, 1);
  const Frame& f = s.frames()[0];
  ASSERT_EQ(f.count, 51u * 181u);  // every ray meets the closed room within 8 m
  // f = 90 deg (row 50), t = 0: from (d, 0, -d) straight up to the ceiling at 3.5 m.
  const Eigen::Vector3d up = pointOf(f, 50 * 181 + 90);
  EXPECT_NEAR(up.x(), 0.1, 1e-5);
  EXPECT_NEAR(up.y(), 0.0, 1e-5);
  EXPECT_NEAR(up.z(), 3.5 - 0.25, 1e-5);
  // f = 0 (row 5), t = 0: level, to the wall x = 4 from x = 2.15.
  const Eigen::Vector3d ahead = pointOf(f, 5 * 181 + 90);
  EXPECT_NEAR(ahead.x(), 4.0 - 2.15, 1e-5);
  EXPECT_NEAR(ahead.z(), 0.0, 1e-5);
}

}  // namespace sim_sensor_test
