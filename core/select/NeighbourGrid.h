#pragma once
// A voxel hash over a point set for fixed-radius neighbour search: points sorted by their
// cell (cell size = the search radius), a hash map from cell to its run of points. A
// query visits the 27 cells around a point.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/select/PointSet.h"

namespace ghostlab::select {

class NeighbourGrid {
 public:
  /// Indexes the shown points of `points` with cubic cells of edge `radius` (> 0; throws
  /// std::invalid_argument otherwise). `points` must outlive the grid.
  NeighbourGrid(const PointSet& points, float radius);

  float radius() const { return radius_; }
  std::size_t indexedPoints() const { return order_.size(); }

  /// Calls f(index) for every indexed point within `radius` of p (p itself included when
  /// it is indexed).
  template <class F>
  void forEachNeighbour(const Eigen::Vector3f& p, F&& f) const {
    const int cx = cellOf(p.x()), cy = cellOf(p.y()), cz = cellOf(p.z());
    const float r2 = radius_ * radius_;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (std::uint32_t k = it->second.first; k < it->second.second; ++k) {
            const std::uint32_t j = order_[k];
            const float* q = points_.xyz + 3 * std::size_t(j);
            const float ex = q[0] - p.x(), ey = q[1] - p.y(), ez = q[2] - p.z();
            if (ex * ex + ey * ey + ez * ez <= r2) f(j);
          }
        }
  }

 private:
  int cellOf(float v) const { return int(std::floor(v * inv_)); }
  static std::uint64_t key(int x, int y, int z);

  PointSet points_;
  float radius_, inv_;
  std::vector<std::uint32_t> order_;  // indexed points, sorted by cell key
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells_;  // [begin, end) in order_
};

}  // namespace ghostlab::select
