#pragma once
// Integer voxels and the voxels a ray crosses (Amanatides & Woo's 3-D DDA).
// Voxel index b(p) = floor(p / r) for resolution r (DESIGN.md).
#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>

namespace ghostlab {

struct VoxelKey {
  std::int32_t x = 0, y = 0, z = 0;
  bool operator==(const VoxelKey&) const = default;
};

inline VoxelKey voxelOf(const Eigen::Vector3f& p, float resolution) {
  const float inv = 1.0f / resolution;
  return {std::int32_t(std::floor(p.x() * inv)), std::int32_t(std::floor(p.y() * inv)),
          std::int32_t(std::floor(p.z() * inv))};
}

/// Centre of a voxel in world coordinates.
inline Eigen::Vector3f voxelCentre(const VoxelKey& k, float resolution) {
  return {(float(k.x) + 0.5f) * resolution, (float(k.y) + 0.5f) * resolution,
          (float(k.z) + 0.5f) * resolution};
}

/// Calls visit(VoxelKey) for every voxel the segment origin -> end passes through, in
/// order from the origin's voxel, excluding the voxel that holds `end`. The traversal stops
/// `stopShort` metres before `end` (0 = up to the end voxel), so a caller can keep the cells
/// next to a surface from being carved by rays that graze it. Returns the end voxel.
template <class Visit>
VoxelKey traverseRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& end, float resolution,
                     Visit&& visit, float stopShort = 0.0f) {
  const VoxelKey last = voxelOf(end, resolution);
  Eigen::Vector3f dir = end - origin;
  const float length = dir.norm();
  const float travel = length - stopShort;
  if (!(travel > 0.0f)) return last;
  dir /= length;
  const float inv = 1.0f / resolution;
  int cell[3] = {int(std::floor(origin.x() * inv)), int(std::floor(origin.y() * inv)),
                 int(std::floor(origin.z() * inv))};
  const int lastCell[3] = {last.x, last.y, last.z};
  int step[3];
  float tMax[3], tDelta[3];
  constexpr float kInf = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    const float d = dir[a];
    if (d > 0) {
      step[a] = 1;
      tDelta[a] = resolution / d;
      tMax[a] = ((float(cell[a]) + 1.0f) * resolution - origin[a]) / d;
    } else if (d < 0) {
      step[a] = -1;
      tDelta[a] = -resolution / d;
      tMax[a] = (float(cell[a]) * resolution - origin[a]) / d;
    } else {
      step[a] = 0;
      tDelta[a] = kInf;
      tMax[a] = kInf;
    }
  }
  float t = 0.0f;
  // Bounded by the number of cell boundaries the segment can cross (guards float drift).
  const int maxSteps = int(length * inv) * 3 + 3;
  for (int n = 0; n <= maxSteps; ++n) {
    if (cell[0] == lastCell[0] && cell[1] == lastCell[1] && cell[2] == lastCell[2]) break;
    if (t > travel) break;
    visit(VoxelKey{cell[0], cell[1], cell[2]});
    const int a = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
    t = tMax[a];
    cell[a] += step[a];
    tMax[a] += tDelta[a];
  }
  return last;
}

}  // namespace ghostlab
