#include "core/filters/VisibilityFilter.h"

#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/filters/DenseGrid.h"
#include "core/filters/VoxelCount.h"

namespace ghostlab {

Mask VisibilityFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (!(params.gap >= 0.0f)) throw std::invalid_argument("visibility: gap must be >= 0");
  if (!(params.depth >= 0.0f)) throw std::invalid_argument("visibility: depth must be >= 0");
  if (params.minCount < 1) throw std::invalid_argument("visibility: min_count must be >= 1");
  const FusedCloud& cloud = session.cloud();
  const std::size_t n = cloud.size();
  Mask keep(n, 0);
  if (n == 0) return keep;
  const DenseGrid grid = DenseGrid::covering(activeBounds(cloud, active), params.resolution, "visibility");
  if (grid.cells() == 0) return keep;
  const VoxelCounts vc = countVoxelsWithKeys(grid, cloud, active);
  const std::vector<std::uint32_t>& counts = vc.counts;
  reportProgress(progress, 0.4);

  // Per column, below[z] = occupied voxels at levels < z, so the occupied count in levels
  // [a, b] is below[b + 1] - below[a]; from it, the decision for every cell of the column
  // (keepCell), so each point's decision is one look-up by its key.
  const int skip = 1 + int(std::floor(params.gap * grid.inv + 1e-6f));  // levels z - skip and lower
  const int span = params.depth > 0 ? std::max(1, int(std::ceil(params.depth * grid.inv - 1e-6f))) : grid.nz;
  const std::size_t columns = std::size_t(grid.nx) * std::size_t(grid.ny);
  std::vector<std::uint8_t> keepCell(grid.cells());
  const std::uint32_t minCount = std::uint32_t(params.minCount);
  // Blocks of columns, level by level, so both passes read the grid row by row.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, columns, 512), [&](const tbb::blocked_range<std::size_t>& r) {
    const std::size_t w = r.size(), nz = std::size_t(grid.nz);
    std::vector<std::uint32_t> below((nz + 1) * w, 0);  // level-major: below[z * w + column]
    for (std::size_t z = 0; z < nz; ++z) {
      const std::uint32_t* cnt = counts.data() + columns * z + r.begin();
      const std::uint32_t* prev = below.data() + z * w;
      std::uint32_t* next = below.data() + (z + 1) * w;
      for (std::size_t j = 0; j < w; ++j) next[j] = prev[j] + (cnt[j] >= minCount);
    }
    for (std::size_t z = 0; z < nz; ++z) {
      const int hi = std::max(int(z) - skip + 1, 0);  // exclusive top level + 1
      const int lo = std::max(hi - span, 0);
      const std::uint32_t* bh = below.data() + std::size_t(hi) * w;
      const std::uint32_t* bl = below.data() + std::size_t(lo) * w;
      std::uint8_t* kc = keepCell.data() + columns * z + r.begin();
      for (std::size_t j = 0; j < w; ++j) kc[j] = bh[j] == bl[j];
    }
  });
  reportProgress(progress, 0.6);

  keepByCell(vc, keepCell, active, keep);
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
