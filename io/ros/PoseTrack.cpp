#include "io/ros/PoseTrack.h"

#include <algorithm>

namespace ghostlab::io {

Eigen::Isometry3d StampedPose::isometry() const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = rotation.normalized().toRotationMatrix();
  t.translation() = translation;
  return t;
}

void PoseTrack::add(const StampedPose& p) {
  if (!poses_.empty() && p.stamp < poses_.back().stamp) sorted_ = false;
  poses_.push_back(p);
}

void PoseTrack::sort() const {
  if (sorted_) return;
  std::stable_sort(poses_.begin(), poses_.end(),
                   [](const StampedPose& a, const StampedPose& b) { return a.stamp < b.stamp; });
  sorted_ = true;
}

double PoseTrack::firstStamp() const {
  sort();
  return poses_.empty() ? 0.0 : poses_.front().stamp;
}
double PoseTrack::lastStamp() const {
  sort();
  return poses_.empty() ? 0.0 : poses_.back().stamp;
}

bool PoseTrack::at(double stamp, StampedPose& out, bool* clamped, double tolerance) const {
  if (poses_.empty()) return false;
  sort();
  if (clamped) *clamped = false;
  auto it = std::lower_bound(poses_.begin(), poses_.end(), stamp,
                             [](const StampedPose& p, double t) { return p.stamp < t; });
  if (it == poses_.end()) {
    out = poses_.back();
    if (clamped) *clamped = stamp - out.stamp > tolerance;
    out.stamp = stamp;
    return true;
  }
  if (it == poses_.begin() || it->stamp == stamp) {
    out = *it;
    if (clamped) *clamped = out.stamp - stamp > tolerance;
    out.stamp = stamp;
    return true;
  }
  const StampedPose& a = *(it - 1);
  const StampedPose& b = *it;
  const double s = (stamp - a.stamp) / (b.stamp - a.stamp);
  out.stamp = stamp;
  out.translation = a.translation + s * (b.translation - a.translation);
  out.rotation = a.rotation.normalized().slerp(s, b.rotation.normalized());
  out.covariance = a.covariance + s * (b.covariance - a.covariance);
  return true;
}

void PoseTrack::forgetBefore(double stamp) {
  sort();
  auto it = std::lower_bound(poses_.begin(), poses_.end(), stamp,
                             [](const StampedPose& p, double t) { return p.stamp < t; });
  if (it == poses_.begin()) return;
  poses_.erase(poses_.begin(), it - 1);
}

PoseSource posesAt(double stamp, const RobotTracks& t, const Eigen::Isometry3d& mount, double tolerance,
                   FrameMeta& meta, bool& clamped) {
  clamped = false;
  StampedPose p;
  bool c = false;
  std::optional<Pose2> odometry;
  if (t.odometry && t.odometry->at(stamp, p, &c, tolerance)) {
    odometry = Pose2::fromIsometry(p.isometry());
    clamped |= c;
  }
  PoseSource how = PoseSource::AsGiven;
  if (t.estimate && t.estimate->at(stamp, p, &c, tolerance)) {
    clamped |= c;
    const Eigen::Isometry3d body = p.isometry();
    meta.estimate = Pose2::fromIsometry(body);
    meta.covariance = p.covariance;
    meta.sensorPose = body * mount;
    meta.odometry = odometry.value_or(meta.estimate);
  } else if (odometry) {
    how = PoseSource::Filter;
    meta.odometry = *odometry;
  } else {
    meta.sensorPose = mount;
  }
  if (t.truth && t.truth->at(stamp, p)) meta.truth = Pose2::fromIsometry(p.isometry());
  return how;
}

}  // namespace ghostlab::io
