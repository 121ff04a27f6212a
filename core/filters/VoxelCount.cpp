#include "core/filters/VoxelCount.h"

#include <atomic>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace ghostlab {

std::vector<std::uint32_t> countVoxels(const DenseGrid& grid, const FusedCloud& cloud,
                                       const Mask* active) {
  const std::size_t cells = grid.cells();
  std::vector<std::uint32_t> counts(cells, 0);
  const std::size_t n = cloud.size();
  if (cells == 0 || n == 0) return counts;
  const float* xyz = cloud.xyz.data();
  const std::uint8_t* act = active ? active->data() : nullptr;
  const int threads = tbb::this_task_arena::max_concurrency();
  // Per-thread grids when copying them costs less than a tenth of the points' pass.
  if (threads > 1 && cells * std::size_t(threads) <= n / 2) {
    tbb::enumerable_thread_specific<std::vector<std::uint32_t>> local(
        [&] { return std::vector<std::uint32_t>(cells, 0); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        std::uint32_t* c = local.local().data();
                        if (act) {
                          for (std::size_t i = r.begin(); i < r.end(); ++i)
                            c[grid.index(xyz + 3 * i)] += act[i];
                        } else {
                          for (std::size_t i = r.begin(); i < r.end(); ++i) ++c[grid.index(xyz + 3 * i)];
                        }
                      });
    for (const auto& l : local)
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 1 << 14),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for (std::size_t k = r.begin(); k < r.end(); ++k) counts[k] += l[k];
                        });
  } else if (threads > 1) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1 << 15),
                      [&](const tbb::blocked_range<std::size_t>& r) {
                        for (std::size_t i = r.begin(); i < r.end(); ++i) {
                          if (act && !act[i]) continue;
                          std::atomic_ref<std::uint32_t>(counts[grid.index(xyz + 3 * i)])
                              .fetch_add(1, std::memory_order_relaxed);
                        }
                      });
  } else {
    for (std::size_t i = 0; i < n; ++i) counts[grid.index(xyz + 3 * i)] += act ? act[i] : 1u;
  }
  return counts;
}

}  // namespace ghostlab
