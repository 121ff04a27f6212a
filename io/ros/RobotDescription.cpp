#include "io/ros/RobotDescription.h"

#include <cmath>

#include "io/ros/UrdfBody.h"

namespace ghostlab::io {

namespace {

/// "robot1/base_link" -> "robot1/": the tf prefix a robot's frames carry.
std::string framePrefix(const std::string& bodyFrame) {
  const std::string f = TransformTree::normalise(bodyFrame);
  const auto p = f.rfind('/');
  return p == std::string::npos ? std::string() : f.substr(0, p + 1);
}

/// A 2-D laser's kind by where its mount points the scan plane: tilted more than 2 degrees
/// down or up, else level.
SensorKind laserKind(const Eigen::Isometry3d& mount) {
  const Eigen::Vector3d forward = mount.linear() * Eigen::Vector3d::UnitX();
  const double pitch = std::atan2(forward.z(), std::hypot(forward.x(), forward.y()));
  constexpr double kLevel = 2.0 * M_PI / 180.0;
  if (pitch < -kLevel) return SensorKind::DownLaser;
  if (pitch > kLevel) return SensorKind::UpLaser;
  return SensorKind::Laser2D;
}

}  // namespace

bool liesInSensorPlane(const PointBuffer& points) {
  if (points.size() < 3) return false;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::abs(points.xyz[3 * i + 2]) > 1e-3f) return false;
  return true;
}

Robot describeRobot(const RobotEvidence& e, TransformTree& tf, RobotLogInfo& info, std::vector<std::string>& notes) {
  Robot r;
  r.name = e.name;
  r.displayColour = teamColour(e.index);
  r.sensor = e.configSensor;
  r.bodySource = "default";
  bool fromTeam = false;
  if (e.team)
    for (std::size_t k = 0; k < e.team->namespaces.size(); ++k)
      if (e.team->namespaces[k] == e.name) {
        r = e.team->robots[k];
        r.bodySource = "team message";
        fromTeam = true;
      }
  r.id = 0;
  info.sensorTopic = e.sensorTopic;

  std::optional<UrdfRobot> urdf;
  if (e.urdf) {
    try {
      urdf = readUrdf(*e.urdf, e.urdfSource);
    } catch (const std::exception& ex) {
      notes.push_back(e.name + ": " + ex.what() + "; its body and mount come from elsewhere");
    }
  }
  auto addUrdfJoints = [&] {
    // Joints fill what tf does not say (tf_static, as published, wins).
    const std::string prefix = framePrefix(e.bodyFrame);
    for (const LogTransform& j : urdf->joints)
      if (!tf.hasParent(prefix + j.child)) tf.set(prefix + j.parent, prefix + j.child, j.parentFromChild);
  };
  const bool ownFrame =
      e.sensorFrame.empty() || TransformTree::normalise(e.sensorFrame) == TransformTree::normalise(e.bodyFrame);
  Eigen::Isometry3d mount;
  if (!ownFrame && tf.lookup(e.bodyFrame, e.sensorFrame, mount)) {
    r.mount = mount;
    info.mountSource = "tf";
    if (urdf) addUrdfJoints();
  } else {
    if (urdf) addUrdfJoints();
    if (!ownFrame && tf.lookup(e.bodyFrame, e.sensorFrame, mount)) {
      r.mount = mount;
      info.mountSource = "URDF";
    } else if (!ownFrame) {
      info.mountSource = "none";
      notes.push_back(e.name + ": no transform from " + e.bodyFrame + " to its sensor frame " + e.sensorFrame +
                      " (no tf_static, no URDF joint): the sensor is taken at the body's origin, level");
    }
  }
  if (e.firstSeq && *e.firstSeq > 0) {
    info.missedBefore = *e.firstSeq;
    const std::string n = std::to_string(*e.firstSeq);
    notes.push_back(e.name + ": " + n + " frame" + (*e.firstSeq == 1 ? "" : "s") + " on " + e.sensorTopic +
                    (e.live ? " were sent before the subscription" : " came before the log began") +
                    " (the first header seq is " + n + ")");
  }
  if (!fromTeam && r.sensor == SensorKind::Unknown && !e.sensorTopic.empty()) {
    if (e.laserScan || e.planar) r.sensor = laserKind(r.mount);
    else r.sensor = e.organized ? SensorKind::DepthCamera : SensorKind::Lidar3D;
  }
  if (!fromTeam) {
    if (e.configBody) {
      r.body = *e.configBody;
      r.bodySource = "config";
    } else if (urdf && urdf->body) {
      r.body = *urdf->body;
      r.bodySource = "URDF";
    }
  }
  if (urdf)
    for (const std::string& s : urdf->skipped) notes.push_back(e.name + ": URDF " + s);
  return r;
}

}  // namespace ghostlab::io
