#include "core/select/SelectionGrowth.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "core/select/NeighbourGrid.h"

namespace ghostlab::select {

std::size_t growSelection(const PointSet& points, Selection& selection, float radius, int maxSteps) {
  if (selection.size() != points.count)
    throw std::invalid_argument("grow: selection of " + std::to_string(selection.size()) +
                                " points for a cloud of " + std::to_string(points.count));
  const NeighbourGrid grid(points, radius);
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
