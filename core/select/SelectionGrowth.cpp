#include "core/select/SelectionGrowth.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/select/NeighbourGrid.h"

namespace ghostlab::select {

std::size_t growSelection(const PointSet& points, Selection& selection, float radius, int maxSteps) {
  if (selection.size() != points.count)
    throw std::invalid_argument("grow: selection of " + std::to_string(selection.size()) +
                                " points for a cloud of " + std::to_string(points.count));
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("grow: radius " + std::to_string(radius) + " must be positive");
  // With a ring limit nothing beyond maxSteps * radius of the selection's bounding box can
  // be reached: index only the shown points within that box (a short pass instead of
  // hashing the whole cloud).
  std::vector<std::uint8_t> near;
  PointSet indexed = points;
  if (maxSteps > 0 && !selection.empty()) {
    Eigen::AlignedBox3f box;
    for (std::uint32_t i : selection.indices()) box.extend(Eigen::Map<const Eigen::Vector3f>(points.xyz + 3 * std::size_t(i)));
    box.min().array() -= float(maxSteps) * radius;
    box.max().array() += float(maxSteps) * radius;
    near.resize(points.count);
    for (std::size_t i = 0; i < points.count; ++i)
      near[i] = std::uint8_t(points.isShown(i) && box.contains(Eigen::Map<const Eigen::Vector3f>(points.xyz + 3 * i)));
    indexed.shown = near.data();
  }
  const NeighbourGrid grid(indexed, radius);
  std::vector<std::uint32_t> frontier = selection.indices(), next;
  std::size_t added = 0;
  for (int step = 0; !frontier.empty() && (maxSteps <= 0 || step < maxSteps); ++step) {
    next.clear();
    for (std::uint32_t i : frontier) {
      grid.forEachNeighbour(Eigen::Map<const Eigen::Vector3f>(points.xyz + 3 * std::size_t(i)),
                            [&](std::uint32_t j) {
                              if (!selection.contains(j)) {
                                selection.set(j, true);
                                next.push_back(j);
                              }
                            });
    }
    added += next.size();
    frontier.swap(next);
  }
  return added;
}

}  // namespace ghostlab::select
