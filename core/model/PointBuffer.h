#pragma once
// Points of one frame as structure-of-arrays: xyz interleaved (3 floats a point, the layout
// VTK and PCL take without conversion), colour as 3 bytes a point, intensity as a float.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace ghostlab {

struct PointBuffer {
  std::vector<float> xyz;           // 3 per point
  std::vector<std::uint8_t> rgb;    // 3 per point (empty = no colour)
  std::vector<float> intensity;     // 1 per point (empty = no intensity)

  std::size_t size() const { return xyz.size() / 3; }
  bool empty() const { return xyz.empty(); }
  bool hasColour() const { return !rgb.empty(); }
  bool hasIntensity() const { return !intensity.empty(); }
  void reserve(std::size_t n, bool colour, bool intens) {
    xyz.reserve(3 * n);
    if (colour) rgb.reserve(3 * n);
    if (intens) intensity.reserve(n);
  }
  Eigen::Map<const Eigen::Vector3f> point(std::size_t i) const {
    return Eigen::Map<const Eigen::Vector3f>(xyz.data() + 3 * i);
  }
};

}  // namespace ghostlab
