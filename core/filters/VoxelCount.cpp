#include "core/filters/VoxelCount.h"
#include "core/SimdClones.h"

#include <algorithm>
#include <atomic>
#include <limits>
#include <stdexcept>

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace ghostlab {

namespace {
constexpr std::size_t kBlock = 256;
constexpr std::size_t kChunk = std::size_t(1) << 15;  // points per task
}  // namespace

// Built for AVX2 as well as the baseline (the loader picks the clone the CPU runs): the
// float-to-int conversions and integer clamps vectorise 8 wide.
GHOSTLAB_AVX2_CLONES
void voxelKeys(const DenseGrid& g, const float* xyz, std::size_t n, std::uint32_t* out) {
  const float ox = g.origin.x(), oy = g.origin.y(), oz = g.origin.z(), inv = g.inv;
  const int mx = g.nx - 1, my = g.ny - 1, mz = g.nz - 1;
  const std::uint32_t sy = std::uint32_t(g.nx), sz = std::uint32_t(g.nx) * std::uint32_t(g.ny);
  alignas(64) float x[kBlock], y[kBlock], z[kBlock];
  for (std::size_t i = 0; i < n; i += kBlock) {
    const std::size_t m = std::min(kBlock, n - i);
    const float* p = xyz + 3 * i;
    for (std::size_t j = 0; j < m; ++j) {
      x[j] = p[3 * j];
      y[j] = p[3 * j + 1];
      z[j] = p[3 * j + 2];
    }
    std::uint32_t* o = out + i;
    for (std::size_t j = 0; j < m; ++j) {
      // Same as DenseGrid::index: truncation of a value >= 0 is floor; clamped into the grid.
      const int cx = std::clamp(int((x[j] - ox) * inv), 0, mx);
      const int cy = std::clamp(int((y[j] - oy) * inv), 0, my);
      const int cz = std::clamp(int((z[j] - oz) * inv), 0, mz);
      o[j] = std::uint32_t(cx) + sy * std::uint32_t(cy) + sz * std::uint32_t(cz);
    }
  }
}

VoxelCounts countVoxelsWithKeys(const DenseGrid& grid, const FusedCloud& cloud, const Mask* active) {
  const std::size_t cells = grid.cells();
  if (cells >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
    throw std::invalid_argument("voxel count: grid too large for 32-bit cell keys");
  VoxelCounts out;
  out.counts.assign(cells, 0);
  const std::size_t n = cloud.size();
  if (cells == 0 || n == 0) return out;
  out.keys = std::make_unique_for_overwrite<std::uint32_t[]>(n);  // every entry written below
  const float* xyz = cloud.xyz.data();
  const std::uint8_t* act = active ? active->data() : nullptr;
  std::uint32_t* keys = out.keys.get();
  std::uint32_t* counts = out.counts.data();
  // One chunk: its keys, then its counts (the keys are still in cache).
  auto countChunk = [&](std::size_t b, std::size_t e, auto&& add) {
    voxelKeys(grid, xyz + 3 * b, e - b, keys + b);
    if (act) {
      for (std::size_t i = b; i < e; ++i)
        if (act[i]) add(keys[i]);
    } else {
      for (std::size_t i = b; i < e; ++i) add(keys[i]);
    }
  };
  const int threads = tbb::this_task_arena::max_concurrency();
  if (threads <= 1 || n <= kChunk) {
    countChunk(0, n, [&](std::uint32_t k) { ++counts[k]; });
  } else if (cells * std::size_t(threads) <= n / 2) {
    // Per-thread grids when copying them costs less than a tenth of the points' pass.
    tbb::enumerable_thread_specific<std::vector<std::uint32_t>> local(
        [&] { return std::vector<std::uint32_t>(cells, 0); });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kChunk), [&](const tbb::blocked_range<std::size_t>& r) {
      std::uint32_t* c = local.local().data();
      countChunk(r.begin(), r.end(), [c](std::uint32_t k) { ++c[k]; });
    });
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, cells, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
      for (const auto& l : local)
        for (std::size_t k = r.begin(); k < r.end(); ++k) counts[k] += l[k];
    });
  } else {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kChunk), [&](const tbb::blocked_range<std::size_t>& r) {
      countChunk(r.begin(), r.end(), [counts](std::uint32_t k) {
        std::atomic_ref<std::uint32_t>(counts[k]).fetch_add(1, std::memory_order_relaxed);
      });
    });
  }
  return out;
}

std::vector<std::uint32_t> countVoxels(const DenseGrid& grid, const FusedCloud& cloud, const Mask* active) {
  return countVoxelsWithKeys(grid, cloud, active).counts;
}

void keepByCell(const VoxelCounts& vc, const std::vector<std::uint8_t>& keepCell, const Mask* active, Mask& keep) {
  const std::uint32_t* keys = vc.keys.get();
  const std::uint8_t* kc = keepCell.data();
  const std::uint8_t* act = active ? active->data() : nullptr;
  std::uint8_t* out = keep.data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, keep.size(), 1 << 15),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      if (act) {
                        for (std::size_t i = r.begin(); i < r.end(); ++i) out[i] = std::uint8_t(kc[keys[i]] & act[i]);
                      } else {
                        for (std::size_t i = r.begin(); i < r.end(); ++i) out[i] = kc[keys[i]];
                      }
                    });
}

}  // namespace ghostlab
