#pragma once
// The fused map: every frame's points in the world frame, structure-of-arrays, each point
// knowing its frame (hence robot, sensor and time).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>  // AlignedBox3f

namespace ghostlab {

struct FusedCloud {
  std::vector<float> xyz;            // 3 per point, world frame
  std::vector<std::uint8_t> rgb;     // 3 per point (grey where the sensor has no colour)
  std::vector<float> intensity;      // 1 per point (0 where the sensor has none)
  std::vector<std::uint32_t> frame;  // frame index of each point

  std::size_t size() const { return frame.size(); }
  bool empty() const { return frame.empty(); }
  Eigen::Map<const Eigen::Vector3f> point(std::size_t i) const {
    return Eigen::Map<const Eigen::Vector3f>(xyz.data() + 3 * i);
  }
  Eigen::AlignedBox3f bounds() const;
};

}  // namespace ghostlab
