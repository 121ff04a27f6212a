#pragma once
// Hand-built sessions for the filter tests: robots with the default Pioneer-sized body and
// frames whose sensor pose is given (PoseSource::AsGiven), points in world coordinates.
#include <vector>

#include "core/model/Session.h"

namespace ghostlab::test {

inline Session teamOf(int robots) {
  Session s;
  for (int r = 0; r < robots; ++r) {
    Robot rb;
    rb.id = r;
    rb.name = "r" + std::to_string(r);
    s.robots.push_back(rb);
  }
  return s;
}

/// Appends a frame of robot r at time t, robot body at `pose`, sensor at `sensor` (world),
/// with world-frame points (stored with an identity-rotation sensor pose so local = world - sensor)
/// and, optionally, one intensity each.
inline std::size_t addFrame(Session& s, int r, double t, const Pose2& pose, const Eigen::Vector3d& sensor,
                            const std::vector<Eigen::Vector3f>& pts, const std::vector<Rgb8>& colours = {},
                            const Eigen::Matrix3d& cov = Eigen::Matrix3d::Zero(),
                            const std::vector<float>& intensity = {}) {
  FrameData fd;
  fd.meta.robot = r;
  fd.meta.stamp = t;
  fd.meta.odometry = pose;
  fd.meta.estimate = pose;
  fd.meta.covariance = cov;
  fd.meta.sensorPose = Eigen::Isometry3d::Identity();
  fd.meta.sensorPose.translation() = sensor;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Eigen::Vector3f l = pts[i] - sensor.cast<float>();
    fd.points.xyz.insert(fd.points.xyz.end(), {l.x(), l.y(), l.z()});
    if (!colours.empty()) fd.points.rgb.insert(fd.points.rgb.end(), {colours[i].r, colours[i].g, colours[i].b});
  }
  fd.points.intensity = intensity;
  return s.append(std::move(fd), PoseSource::AsGiven);
}

inline Session cloudOf(const std::vector<Eigen::Vector3f>& pts, const std::vector<Rgb8>& colours = {}) {
  Session s = teamOf(1);
  addFrame(s, 0, 0.0, Pose2{}, Eigen::Vector3d::Zero(), pts, colours);
  return s;
}

}  // namespace ghostlab::test
