// Independent geometric check of the simulator's ground truth: every ghost point, moved to
// the world with the frame's TRUE sensor pose, lies on the body, mast or beacon of the robot
// its label names (at that robot's true pose of the frame's time), and every static point
// lies on a wall, the floor, the ceiling or an obstacle face. The distances are computed here
// from the session's own description (robots, room), not with the simulator's ray caster.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/model/Session.h"
#include "core/sim/TeamSimulator.h"

using namespace ghostlab;
using namespace ghostlab::sim;

namespace {

/// Distance from p to the surface of an axis-aligned box.
double boxSurfaceDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  if (outside.squaredNorm() > 0) return outside.norm();
  return std::min((p - lo).minCoeff(), (hi - p).minCoeff());
}

double cylinderSurfaceDistance(const Eigen::Vector3d& p, double radius, double z0, double z1) {
  const double rho = std::hypot(p.x(), p.y());
  const double dr = rho - radius, dz = std::max(z0 - p.z(), p.z() - z1);
  if (dr <= 0 && dz <= 0) return std::min(-dr, -dz);  // inside
  return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
}

/// Distance from a world point to robot `r`'s surfaces at pose `pose`.
double robotSurfaceDistance(const Robot& robot, const Pose2& pose, const Eigen::Vector3d& world) {
  const Eigen::Vector3d p = pose.toIsometry().inverse() * world;
  const RobotBody& b = robot.body;
  const Eigen::Vector3d half = 0.5 * b.size.cast<double>(), mh = 0.5 * b.mastSize.cast<double>();
  const double body = boxSurfaceDistance(p, {-half.x(), -half.y(), b.wheelClearance},
                                         {half.x(), half.y(), b.topOfBody()});
  const double mast = boxSurfaceDistance(p, {-mh.x(), -mh.y(), b.topOfBody()}, {mh.x(), mh.y(), b.topOfMast()});
  const double beacon = cylinderSurfaceDistance(p, b.beaconRadius, b.topOfMast(), b.topOfMast() + b.beaconHeight);
  return std::min({body, mast, beacon});
}

double roomSurfaceDistance(const Room& room, const Eigen::Vector3d& p) {
  const Eigen::Vector3d size = room.size.cast<double>();
  double d = std::min(p.minCoeff(), (size - p).minCoeff());
  d = std::abs(d);
  for (const Obstacle& o : room.obstacles)
    d = std::min(d, boxSurfaceDistance(p, o.box.min().cast<double>(), o.box.max().cast<double>()));
  return d;
}

/// The hard bound of the sensor's noise for a point at local position q (noise is clamped
/// at 3 sigma along the ray), plus float rounding of the stored coordinates.
double noiseBound(const ScenarioSpec& spec, const Robot& robot, const Eigen::Vector3d& q) {
  const SensorSpec& s = spec.robots[std::size_t(robot.id)].sensor;
  double bound = 0;
  switch (robot.sensor) {
    case SensorKind::DownLaser:
    case SensorKind::UpLaser: bound = 3 * s.laser.rangeNoise; break;
    case SensorKind::MirrorLaser: bound = 3 * s.mirror.rangeNoise; break;
    case SensorKind::Stereo: {
      // Depth noise 3 k z^2 along a ray whose length is |q| / q.x per unit of depth.
      // q.x is the noisy depth; the true one is at most 3 k z^2 beyond it (k z << 1).
      const double z = q.x() * (1 + 3 * s.stereo.depthNoise * q.x() * 1.1);
      bound = 3 * s.stereo.depthNoise * z * z * q.norm() / q.x();
      break;
    }
    default: break;
  }
  return bound + 1e-5;
}

struct CheckResult {
  std::size_t ghosts = 0, statics = 0, badGhosts = 0, badStatics = 0;
  double worstGhost = 0, worstStatic = 0;
};

CheckResult checkSession(const ScenarioSpec& spec, const Session& s) {
  CheckResult res;
  const Room& room = *s.room;
  for (const Frame& f : s.frames()) {
    const Robot& sensorRobot = s.robots[std::size_t(f.meta.robot)];
    const Eigen::Isometry3d sensorPose = f.meta.truth->toIsometry() * sensorRobot.mount;
    for (std::size_t i = 0; i < f.count; ++i) {
      const Eigen::Vector3d q(f.localXyz[3 * i], f.localXyz[3 * i + 1], f.localXyz[3 * i + 2]);
      const Eigen::Vector3d w = sensorPose * q;
      const LabelCode code = s.truth().codes[f.offset + i];
      const double tol = noiseBound(spec, sensorRobot, q);
      if (label::isGhost(code)) {
        const int k = label::ghostRobot(code);
        Pose2 other;
        EXPECT_TRUE(s.truePoseAt(k, f.meta.stamp, other));
        EXPECT_NE(k, f.meta.robot);
        const double d = robotSurfaceDistance(s.robots[std::size_t(k)], other, w);
        ++res.ghosts;
        res.worstGhost = std::max(res.worstGhost, d - tol);
        if (d > tol) ++res.badGhosts;
      } else {
        EXPECT_EQ(code, label::kStatic);
        const double d = roomSurfaceDistance(room, w);
        ++res.statics;
        res.worstStatic = std::max(res.worstStatic, d - tol);
        if (d > tol) ++res.badStatics;
      }
    }
  }
  return res;
}

ScenarioSpec smallTeam(SensorKind a, SensorKind b, SensorKind c) {
  ScenarioSpec s;
  s.robots = {teamRobot(0, a), teamRobot(1, b), teamRobot(2, c)};
  s.frameRate = 2.0;
  return s;
}

}  // namespace

TEST(SimGeometry, LaserTeamPointsLieOnWhatTheirLabelsName) {
  ScenarioSpec spec = smallTeam(SensorKind::DownLaser, SensorKind::UpLaser, SensorKind::DownLaser);
  const Session s = simulate(spec, 11);
  const CheckResult r = checkSession(spec, s);
  EXPECT_GT(r.ghosts, 100u);
  EXPECT_GT(r.statics, 10000u);
  EXPECT_EQ(r.badGhosts, 0u) << "worst excess " << r.worstGhost;
  EXPECT_EQ(r.badStatics, 0u) << "worst excess " << r.worstStatic;
}

TEST(SimGeometry, StereoTeamPointsLieOnWhatTheirLabelsName) {
  ScenarioSpec spec = smallTeam(SensorKind::Stereo, SensorKind::Stereo, SensorKind::Stereo);
  for (RobotSpec& r : spec.robots) {
    r.sensor.stereo.columns = 48;
    r.sensor.stereo.rows = 36;
    r.sensor.yawDeg = 50;
  }
  spec.maxFramesPerRobot = 60;
  const Session s = simulate(spec, 12);
  const CheckResult r = checkSession(spec, s);
  EXPECT_GT(r.ghosts, 100u);
  EXPECT_GT(r.statics, 10000u);
  EXPECT_EQ(r.badGhosts, 0u) << "worst excess " << r.worstGhost;
  EXPECT_EQ(r.badStatics, 0u) << "worst excess " << r.worstStatic;
}

TEST(SimGeometry, MirrorTeamStopAndScanPointsLieOnWhatTheirLabelsName) {
  ScenarioSpec spec;
  for (int i = 0; i < 4; ++i) {
    spec.robots.push_back(teamRobot(i, SensorKind::MirrorLaser));
    spec.robots.back().sensor.mirror.stepDeg = 2.0;
    spec.robots.back().sensor.mirror.mirrorStepDeg = 5.0;
  }
  spec.track.stopAndScan = true;
  spec.track.scans = 6;
  const Session s = simulate(spec, 13);
  ASSERT_EQ(s.frames().size(), 24u);
  const CheckResult r = checkSession(spec, s);
  EXPECT_GT(r.ghosts, 100u);
  EXPECT_EQ(r.badGhosts, 0u) << "worst excess " << r.worstGhost;
  EXPECT_EQ(r.badStatics, 0u) << "worst excess " << r.worstStatic;
}
