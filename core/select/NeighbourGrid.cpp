#include "core/select/NeighbourGrid.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include <tbb/parallel_sort.h>

namespace ghostlab::select {

std::uint64_t NeighbourGrid::key(int x, int y, int z) {
  // 21 bits per axis around an offset: +-2^20 cells (10 km at 1 cm); beyond that cells
  // wrap, which only merges far-apart cells and the distance test still decides.
  constexpr std::uint64_t kMask = (1u << 21) - 1;
  constexpr std::int64_t kOffset = 1 << 20;
  return (std::uint64_t(std::int64_t(x) + kOffset) & kMask) |
         (std::uint64_t(std::int64_t(y) + kOffset) & kMask) << 21 |
         (std::uint64_t(std::int64_t(z) + kOffset) & kMask) << 42;
}

NeighbourGrid::NeighbourGrid(const PointSet& points, float radius)
    : points_(points), radius_(radius), inv_(radius > 0 ? 1.0f / radius : 0.0f) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("neighbour search radius " + std::to_string(radius) + " must be positive");
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed;
  keyed.reserve(points.count);
  for (std::size_t i = 0; i < points.count; ++i) {
    if (!points.isShown(i)) continue;
    const float* p = points.xyz + 3 * i;
    keyed.emplace_back(key(cellOf(p[0]), cellOf(p[1]), cellOf(p[2])), std::uint32_t(i));
  }
  tbb::parallel_sort(keyed.begin(), keyed.end());
  order_.resize(keyed.size());
  cells_.reserve(keyed.size() / 4 + 16);
  std::size_t begin = 0;
  for (std::size_t k = 0; k < keyed.size(); ++k) {
    order_[k] = keyed[k].second;
    if (k + 1 == keyed.size() || keyed[k + 1].first != keyed[k].first) {
      cells_.emplace(keyed[k].first, std::make_pair(std::uint32_t(begin), std::uint32_t(k + 1)));
      begin = k + 1;
    }
  }
}

}  // namespace ghostlab::select
