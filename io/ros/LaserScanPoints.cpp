#include "io/ros/LaserScanPoints.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ghostlab::io {

ScanPoints laserScanPoints(const LaserScanData& scan, double stamp, const SensorPoseAt& sensorPoseAt) {
  const std::size_t n = scan.ranges.size();
  if (!scan.intensities.empty() && scan.intensities.size() != n)
    throw std::runtime_error("LaserScan has " + std::to_string(scan.intensities.size()) + " intensities for " +
                             std::to_string(n) + " ranges");
  if (!std::isfinite(scan.angleMin) || !std::isfinite(scan.angleIncrement) || !std::isfinite(scan.timeIncrement))
    throw std::runtime_error("LaserScan has a non-finite angle_min, angle_increment or time_increment");
  ScanPoints out;
  const bool intensities = !scan.intensities.empty();
  out.points.reserve(n, false, intensities);
  // De-skew only when the beams really are spread in time and the motion is known.
  Eigen::Isometry3d sensorAtStamp;
  const bool deskew = sensorPoseAt && scan.timeIncrement > 0 && n > 1 && sensorPoseAt(stamp, sensorAtStamp);
  const Eigen::Isometry3d stampFromWorld = deskew ? sensorAtStamp.inverse() : Eigen::Isometry3d::Identity();
  const float lo = std::isfinite(scan.rangeMin) ? scan.rangeMin : 0.0f;
  const float hi = std::isfinite(scan.rangeMax) ? scan.rangeMax : INFINITY;
  for (std::size_t i = 0; i < n; ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r) || r < lo || r > hi) {
      ++out.droppedRanges;
      continue;
    }
    const double a = double(scan.angleMin) + double(i) * double(scan.angleIncrement);
    Eigen::Vector3d p(r * std::cos(a), r * std::sin(a), 0.0);
    if (deskew) {
      Eigen::Isometry3d atBeam;
      if (sensorPoseAt(stamp + double(i) * double(scan.timeIncrement), atBeam)) p = stampFromWorld * (atBeam * p);
    }
    out.points.xyz.push_back(float(p.x()));
    out.points.xyz.push_back(float(p.y()));
    out.points.xyz.push_back(float(p.z()));
    if (intensities) out.points.intensity.push_back(scan.intensities[i]);
  }
  return out;
}

}  // namespace ghostlab::io
