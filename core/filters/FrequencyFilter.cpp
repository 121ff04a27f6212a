#include "core/filters/FrequencyFilter.h"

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
  const std::vector<std::uint32_t> counts = countVoxels(grid, cloud, active);
  reportProgress(progress, 0.5);

  struct Moments {
    double n = 0, sum = 0, sq = 0;
  };
  const Moments m = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, counts.size(), 1 << 15), Moments{},
      [&](const tbb::blocked_range<std::size_t>& r, Moments acc) {
        for (std::size_t k = r.begin(); k < r.end(); ++k) {
          const double v = counts[k];
          if (v > 0) {
            acc.n += 1;
            acc.sum += v;
            acc.sq += v * v;
          }
        }
        return acc;
      },
      [](Moments a, const Moments& b) { return Moments{a.n + b.n, a.sum + b.sum, a.sq + b.sq}; });
  if (m.n == 0) return keep;
  const double mean = m.sum / m.n;
  const double sd = std::sqrt(std::max(0.0, m.sq / m.n - mean * mean));
  const double cut = mean - double(params.k) * sd;  // remove when V < cut

  const float* xyz = cloud.xyz.data();
  const std::uint8_t* act = active ? active->data() : nullptr;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i < r.end(); ++i) {
                        const std::uint8_t k = double(counts[grid.index(xyz + 3 * i)]) >= cut;
                        keep[i] = act ? std::uint8_t(k & act[i]) : k;
                      }
                    });
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
