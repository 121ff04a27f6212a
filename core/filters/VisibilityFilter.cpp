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
  const std::vector<std::uint32_t> counts = countVoxels(grid, cloud, active);
  reportProgress(progress, 0.4);

  // below[x, y, z] = occupied voxels of column (x, y) at levels < z, so the occupied count
  // in levels [a, b] is below[b + 1] - below[a]. nz + 1 entries per column, z fastest.
  const int nz1 = grid.nz + 1;
  const std::size_t columns = std::size_t(grid.nx) * std::size_t(grid.ny);
  std::vector<std::uint32_t> below(columns * std::size_t(nz1), 0);
  const std::uint32_t minCount = std::uint32_t(params.minCount);
  tbb::parallel_for(std::size_t(0), columns, [&](std::size_t c) {
    const int x = int(c % std::size_t(grid.nx)), y = int(c / std::size_t(grid.nx));
    std::uint32_t* col = below.data() + c * std::size_t(nz1);
    std::uint32_t acc = 0;
    for (int z = 0; z < grid.nz; ++z) {
      col[z] = acc;
      acc += counts[grid.index(x, y, z)] >= minCount;
    }
    col[grid.nz] = acc;
  });
  reportProgress(progress, 0.6);

  const int skip = 1 + int(std::floor(params.gap * grid.inv + 1e-6f));  // levels z - skip and lower
  const int span = params.depth > 0 ? std::max(1, int(std::ceil(params.depth * grid.inv - 1e-6f))) : grid.nz;
  const float* xyz = cloud.xyz.data();
  const std::uint8_t* act = active ? active->data() : nullptr;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        const float* p = xyz + 3 * i;
                        const int z = grid.clampZ(p[2]);
                        const std::size_t col =
                            (std::size_t(grid.clampX(p[0])) + std::size_t(grid.nx) * std::size_t(grid.clampY(p[1]))) *
                            std::size_t(nz1);
                        const int hi = std::max(z - skip + 1, 0);  // exclusive top level + 1
                        const int lo = std::max(hi - span, 0);
                        const std::uint8_t k = below[col + std::size_t(hi)] == below[col + std::size_t(lo)];
                        keep[i] = act ? std::uint8_t(k & act[i]) : k;
                      }
                    });
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
