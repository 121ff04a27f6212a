#include "core/labels/DisputeClusters.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace ghostlab::labels {

namespace {
struct Cell {
  int x, y, z;
  bool operator==(const Cell&) const = default;
};
struct CellHash {
  std::size_t operator()(const Cell& c) const {
    return (std::size_t(std::uint32_t(c.x)) * 73856093u) ^ (std::size_t(std::uint32_t(c.y)) * 19349663u) ^
           (std::size_t(std::uint32_t(c.z)) * 83492791u);
  }
};
}  // namespace

std::vector<DisputeCluster> clusterDisputes(const FusedCloud& cloud, const std::vector<std::uint32_t>& points,
                                            float radius) {
  if (!(radius > 0)) throw std::invalid_argument("cluster radius must be positive");
  const float inv = 1.0f / radius;
  std::unordered_map<Cell, std::vector<std::uint32_t>, CellHash> cells;  // cell -> indices into points
  std::vector<Cell> cellOf(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (points[k] >= cloud.size())
      throw std::invalid_argument("disputed point " + std::to_string(points[k]) + " of a cloud of " +
                                  std::to_string(cloud.size()));
    const Eigen::Vector3f p = cloud.point(points[k]);
    const Cell c{int(std::floor(p.x() * inv)), int(std::floor(p.y() * inv)), int(std::floor(p.z() * inv))};
    cellOf[k] = c;
    cells[c].push_back(std::uint32_t(k));
  }
  const float r2 = radius * radius;
  std::vector<std::uint8_t> seen(points.size(), 0);
  std::vector<DisputeCluster> out;
  std::vector<std::uint32_t> stack;
  for (std::size_t start = 0; start < points.size(); ++start) {
    if (seen[start]) continue;
    DisputeCluster cl;
    seen[start] = 1;
    stack.assign(1, std::uint32_t(start));
    while (!stack.empty()) {
      const std::uint32_t k = stack.back();
      stack.pop_back();
      cl.members.push_back(k);
      const Eigen::Vector3f p = cloud.point(points[k]);
      cl.box.extend(p);
      const Cell c = cellOf[k];
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const auto it = cells.find(Cell{c.x + dx, c.y + dy, c.z + dz});
            if (it == cells.end()) continue;
            for (std::uint32_t j : it->second)
              if (!seen[j] && (cloud.point(points[j]) - p).squaredNorm() <= r2) {
                seen[j] = 1;
                stack.push_back(j);
              }
          }
    }
    std::sort(cl.members.begin(), cl.members.end());
    out.push_back(std::move(cl));
  }
  std::stable_sort(out.begin(), out.end(), [](const DisputeCluster& a, const DisputeCluster& b) {
    return a.members.size() > b.members.size();
  });
  return out;
}

}  // namespace ghostlab::labels
