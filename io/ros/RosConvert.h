#pragma once
// Conversions between ROS 1 messages and GhostLab's plain types. Included by io/ros/*.cpp
// only (it pulls in the ROS message headers).
#include <Eigen/Geometry>

#include "io/ros/PointCloudDecoder.h"
#include "io/ros/PoseTrack.h"
#include "io/ros/RosMessages.h"

namespace ghostlab::io::ros1 {

inline CloudView viewOf(const PointCloud2& m) {
  CloudView v;
  v.height = m.height;
  v.width = m.width;
  v.bigEndian = m.is_bigendian != 0;
  v.pointStep = m.point_step;
  v.rowStep = m.row_step;
  v.data = m.data.data();
  v.dataSize = m.data.size();
  v.fields.reserve(m.fields.size());
  for (const auto& f : m.fields) v.fields.push_back({std::string(f.name.begin(), f.name.end()), f.offset, f.datatype, f.count});
  return v;
}

template <class PoseMsg, class Cov>
StampedPose stampedPoseOf(double stamp, const PoseMsg& p, const Cov& cov) {
  StampedPose s;
  s.stamp = stamp;
  s.translation = {p.position.x, p.position.y, p.position.z};
  s.rotation = Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
  if (s.rotation.squaredNorm() < 1e-12) s.rotation = Eigen::Quaterniond::Identity();
  s.rotation.normalize();
  // ROS 6x6 covariance order (x, y, z, roll, pitch, yaw): keep the planar x, y, yaw block.
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.covariance(r, c) = cov[std::size_t(6 * idx[r] + idx[c])];
  return s;
}

template <class TransformMsg>
Eigen::Isometry3d isometryOf(const TransformMsg& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q(t.rotation.w, t.rotation.x, t.rotation.y, t.rotation.z);
  if (q.squaredNorm() < 1e-12) q = Eigen::Quaterniond::Identity();
  out.linear() = q.normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(t.translation.x, t.translation.y, t.translation.z);
  return out;
}

template <class PoseMsg>
void setPose(PoseMsg& p, const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  p.position.x = t.translation().x();
  p.position.y = t.translation().y();
  p.position.z = t.translation().z();
  p.orientation.w = q.w();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
}

template <class Cov>
void setPlanarCovariance(Cov& cov, const Eigen::Matrix3d& c) {
  for (auto& v : cov) v = 0;
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) cov[std::size_t(6 * idx[r] + idx[k])] = c(r, k);
}

inline std::string str(const std::basic_string<char, std::char_traits<char>, RosAllocator<char>>& s) {
  return std::string(s.begin(), s.end());
}

}  // namespace ghostlab::io::ros1
