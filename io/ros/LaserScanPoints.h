#pragma once
// A sensor_msgs/LaserScan (ROS 1 or ROS 2) as points in the sensor frame: beam i at angle
// angle_min + i * angle_increment, range r -> (r cos a, r sin a, 0) in the laser's frame
// (x forward, y left, z up). Ranges that are NaN, infinite or outside [range_min,
// range_max] are dropped and counted. The scan's header stamp is the time of its first
// beam; beam i is taken at stamp + i * time_increment. When the sensor moves during the
// scan (`sensorPoseAt` given, time_increment > 0), each beam is placed where the sensor was
// when it fired and expressed in the sensor frame at the stamp, so the scan is de-skewed.
// Plain C++: no ROS headers.
#include <cstddef>
#include <functional>

#include <Eigen/Geometry>

#include "core/model/PointBuffer.h"
#include "io/ros/RecordedLog.h"

namespace ghostlab::io {

struct ScanPoints {
  PointBuffer points;
  std::size_t droppedRanges = 0;  // NaN, inf or outside [range_min, range_max]
};

/// The sensor's world pose at a ROS time (s); false when unknown.
using SensorPoseAt = std::function<bool(double stamp, Eigen::Isometry3d& worldFromSensor)>;

/// Throws std::runtime_error for a scan whose intensities are neither empty nor one per
/// range, or whose angle increment or ranges are not finite.
ScanPoints laserScanPoints(const LaserScanData& scan, double stamp, const SensorPoseAt& sensorPoseAt = {});

}  // namespace ghostlab::io
