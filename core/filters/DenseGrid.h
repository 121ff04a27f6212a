#pragma once
// A dense voxel grid over an axis-aligned box, for the map-based filters: voxel index
// b(p) = floor(p / r) - floor(min / r), flattened x fastest. Dense arrays beat hash maps by 2-3x
// on the cloud sizes GhostLab sees (a 4 x 4 x 3.5 m room at 5 cm is 0.45 M cells).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab {

struct DenseGrid {
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  float resolution = 0.1f;
  float inv = 10.0f;
  int nx = 0, ny = 0, nz = 0;

  /// Cap on the cell count (128 M cells: 512 MB of uint32 counts).
  static constexpr std::size_t kMaxCells = std::size_t(1) << 27;

  /// A grid covering `box`. Throws std::invalid_argument naming `what` when resolution is
  /// not positive or the grid would exceed kMaxCells.
  static DenseGrid covering(const Eigen::AlignedBox3f& box, float resolution, const char* what) {
    if (!(resolution > 0.0f))
      throw std::invalid_argument(std::string(what) + ": resolution must be > 0");
    DenseGrid g;
    g.resolution = resolution;
    g.inv = 1.0f / resolution;
    if (box.isEmpty()) return g;
    // Aligned to multiples of r, so cells are b(p) = floor(p / r) shifted by a whole number.
    g.origin = (box.min() * g.inv).array().floor().matrix() * resolution;
    const Eigen::Vector3f ext = box.max() - g.origin;
    const double cells = (std::floor(double(ext.x()) * g.inv) + 1) *
                         (std::floor(double(ext.y()) * g.inv) + 1) *
                         (std::floor(double(ext.z()) * g.inv) + 1);
    if (cells > double(kMaxCells))
      throw std::invalid_argument(std::string(what) + ": resolution " + std::to_string(resolution) +
                                  " m gives a grid of " + std::to_string(std::size_t(cells)) +
                                  " cells over the cloud's bounds; use a coarser resolution");
    g.nx = int(std::floor(ext.x() * g.inv)) + 1;
    g.ny = int(std::floor(ext.y() * g.inv)) + 1;
    g.nz = int(std::floor(ext.z() * g.inv)) + 1;
    return g;
  }

  std::size_t cells() const { return std::size_t(nx) * std::size_t(ny) * std::size_t(nz); }
  int clampX(float x) const { return std::clamp(int((x - origin.x()) * inv), 0, nx - 1); }
  int clampY(float y) const { return std::clamp(int((y - origin.y()) * inv), 0, ny - 1); }
  int clampZ(float z) const { return std::clamp(int((z - origin.z()) * inv), 0, nz - 1); }
  /// Flat index of a point inside the grid's box (points on the max faces are clamped in).
  std::size_t index(const float* p) const {
    return std::size_t(clampX(p[0])) +
           std::size_t(nx) * (std::size_t(clampY(p[1])) + std::size_t(ny) * std::size_t(clampZ(p[2])));
  }
  std::size_t index(int x, int y, int z) const {
    return std::size_t(x) + std::size_t(nx) * (std::size_t(y) + std::size_t(ny) * std::size_t(z));
  }
  bool contains(int x, int y, int z) const {
    return x >= 0 && y >= 0 && z >= 0 && x < nx && y < ny && z < nz;
  }
};

/// Bounds of the active points of a cloud (all points when active is null), in parallel.
Eigen::AlignedBox3f activeBounds(const FusedCloud& cloud, const Mask* active);

/// Number of active points.
std::size_t activeCount(const Mask* active, std::size_t n);

}  // namespace ghostlab
