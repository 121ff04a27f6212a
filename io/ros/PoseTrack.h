#pragma once
// A robot's stamped poses (odometry, localization estimate or ground truth) as they come
// from a bag or a topic, and the pose at any stamp between them: translation interpolated
// linearly, rotation by slerp, covariance linearly; clamped to the first/last pose outside
// the track. Poses may be added in any order.
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/model/Frame.h"
#include "core/model/Session.h"

namespace ghostlab::io {

struct StampedPose {
  double stamp = 0;  // seconds (ROS time)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // planar (x, y, yaw)

  Eigen::Isometry3d isometry() const;
};

class PoseTrack {
 public:
  void add(const StampedPose& p);
  bool empty() const { return poses_.empty(); }
  std::size_t size() const { return poses_.size(); }
  double firstStamp() const;
  double lastStamp() const;
  /// The pose at `stamp`; false when the track is empty. `clamped` (optional) says the
  /// stamp lay outside the track by more than `tolerance` seconds.
  bool at(double stamp, StampedPose& out, bool* clamped = nullptr, double tolerance = 1e-6) const;
  /// Drops poses older than `stamp` except the last one before it (live tracks stay small).
  void forgetBefore(double stamp);

 private:
  void sort() const;
  mutable std::vector<StampedPose> poses_;
  mutable bool sorted_ = true;
};

/// A robot's tracks at one frame, for a recorded log and a live team alike.
struct RobotTracks {
  const PoseTrack* odometry = nullptr;  // dead reckoning (odometry, or /tf to the body)
  const PoseTrack* estimate = nullptr;  // a localizer's pose, taken as given
  const PoseTrack* truth = nullptr;
};

/// Fills the frame's poses at ROS time `stamp`: the estimate as given (with its covariance)
/// when there is one, else the odometry for the Kalman filter (PoseSource::Filter), else the
/// sensor at its mount in the world frame; the true pose when known. Returns how the frame's
/// pose is to be taken; `clamped` says a stamp lay outside a track by more than `tolerance`.
PoseSource posesAt(double stamp, const RobotTracks& tracks, const Eigen::Isometry3d& mount, double tolerance,
                   FrameMeta& meta, bool& clamped);

}  // namespace ghostlab::io
