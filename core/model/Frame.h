#pragma once
// One scan or stereo image of one robot: when, where (odometry, estimate, truth) and its
// points in the sensor frame.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/model/Labels.h"
#include "core/model/PointBuffer.h"
#include "core/model/Pose2.h"

namespace ghostlab {

/// A planar pose measurement from outside odometry (localization, a tracker, a sighting).
struct PoseMeasurement {
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Identity() * 0.01;
};

struct FrameMeta {
  int robot = 0;
  double stamp = 0;  // seconds since the session start
  Pose2 odometry;    // dead-reckoned body pose
  std::optional<Pose2> truth;                   // true body pose (simulated data)
  std::optional<PoseMeasurement> measurement;   // absolute pose fix at this stamp, if any
  Pose2 estimate;                               // filtered body pose used for fusion
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  // of the estimate (x, y, theta)
  /// World pose of the sensor used for fusion. For team robots it is
  /// estimate * robot.mount; imported 3-D logs (KTH layout) set it directly.
  Eigen::Isometry3d sensorPose = Eigen::Isometry3d::Identity();
  /// Points that arrived invalid (NaN) and were dropped on reading.
  std::size_t droppedInvalid = 0;
};

/// What a source hands to Session::append: the frame's description, its points in the
/// sensor frame, and optionally the ground-truth label of each point.
struct FrameData {
  FrameMeta meta;
  PointBuffer points;
  std::vector<LabelCode> truth;  // empty, or one per point
};

/// A frame as the session keeps it: its metadata, its sensor-frame xyz (for
/// re-registration) and where its points sit in the fused cloud.
struct Frame {
  FrameMeta meta;
  std::vector<float> localXyz;  // 3 per point, sensor frame
  std::size_t offset = 0;       // first fused point
  std::size_t count = 0;        // number of fused points
};

}  // namespace ghostlab
