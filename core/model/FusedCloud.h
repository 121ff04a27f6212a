#pragma once
// The fused map: every frame's points in the world frame, structure-of-arrays, in frame
// order (a point's frame, hence its robot, sensor and time, is the one whose range holds
// it: Session::frameOfPoint; loops over frames visit each frame's run).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // AlignedBox3f

namespace ghostlab {

struct FusedCloud {
  std::vector<float> xyz;            // 3 per point, world frame
  std::vector<std::uint8_t> rgb;     // 3 per point (grey where the sensor has no colour)
  // Empty while no point has an intensity (stereo teams: 4 bytes a point saved); else 1
  // per point, 0 where the sensor has none. Read it through intensityAt.
  std::vector<float> intensity;

  std::size_t size() const { return xyz.size() / 3; }
  bool empty() const { return xyz.empty(); }
  float intensityAt(std::size_t i) const { return intensity.empty() ? 0.0f : intensity[i]; }
  Eigen::Map<const Eigen::Vector3f> point(std::size_t i) const {
    return Eigen::Map<const Eigen::Vector3f>(xyz.data() + 3 * i);
  }
  Eigen::AlignedBox3f bounds() const;
};

}  // namespace ghostlab
