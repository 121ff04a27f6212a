#include "core/filters/FrequencyFilter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "core/filters/DenseGrid.h"
#include "core/filters/VoxelCount.h"

namespace ghostlab {

Mask FrequencyFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (!(params.k >= 0.0f)) throw std::invalid_argument("frequency: k must be >= 0");
  const FusedCloud& cloud = session.cloud();
  const std::size_t n = cloud.size();
  Mask keep(n, 0);
  if (n == 0) return keep;
  const DenseGrid grid = DenseGrid::covering(activeBounds(cloud, active), params.resolution, "frequency");
  if (grid.cells() == 0) return keep;
  const VoxelCounts vc = countVoxelsWithKeys(grid, cloud, active);
  const std::vector<std::uint32_t>& counts = vc.counts;
  reportProgress(progress, 0.5);

  // Moments over the occupied voxels, in integers (exact, branch-free: empty voxels add 0).
  struct Moments {
    std::uint64_t n = 0, sum = 0, sq = 0;
  };
  const Moments m = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, counts.size(), 1 << 15), Moments{},
      [&](const tbb::blocked_range<std::size_t>& r, Moments acc) {
        std::uint64_t cn = 0, cs = 0, cq = 0;
        for (std::size_t k = r.begin(); k < r.end(); ++k) {
          const std::uint64_t v = counts[k];
          cn += v != 0;
          cs += v;
          cq += v * v;
        }
        acc.n += cn;
        acc.sum += cs;
        acc.sq += cq;
        return acc;
      },
      [](Moments a, const Moments& b) { return Moments{a.n + b.n, a.sum + b.sum, a.sq + b.sq}; });
  if (m.n == 0) return keep;
  const double mean = double(m.sum) / double(m.n);
  const double sd = std::sqrt(std::max(0.0, double(m.sq) / double(m.n) - mean * mean));
  const double cut = mean - double(params.k) * sd;  // remove when V < cut

  // Counts are integers: V < cut  <=>  V < ceil(cut).
  const std::uint32_t least = cut <= 0.0 ? 0u : std::uint32_t(std::min(std::ceil(cut), 4294967295.0));
  // The decision per voxel (a byte table a quarter the size of the counts), then per point.
  std::vector<std::uint8_t> keepCell(counts.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, counts.size(), 1 << 15),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t k = r.begin(); k < r.end(); ++k) keepCell[k] = counts[k] >= least;
                    });
  keepByCell(vc, keepCell, active, keep);
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
