#pragma once
// Points per voxel of a dense grid, counted in parallel (per-thread grids merged, or
// relaxed atomic increments when the grid is too large to copy per thread), with every
// point's 32-bit cell index computed once, in blocks the compiler vectorises, so the
// filters' per-point decisions are a table look-up by key.
#include <cstdint>
#include <memory>
#include <vector>

#include "core/filters/DenseGrid.h"
#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab {

struct VoxelCounts {
  std::vector<std::uint32_t> counts;  // per cell: active points in it
  std::unique_ptr<std::uint32_t[]> keys;  // per point (active or not): grid.index(p)
};

/// Cell indices of points [0, n) of xyz into out (grid.index for each).
void voxelKeys(const DenseGrid& grid, const float* xyz, std::size_t n, std::uint32_t* out);

/// Counts and keys of every point of the cloud; only active points are counted.
/// Throws std::invalid_argument when the grid has 2^32 cells or more.
VoxelCounts countVoxelsWithKeys(const DenseGrid& grid, const FusedCloud& cloud, const Mask* active);

/// keep[i] = keepCell[keys[i]] for every point (0 where active[i] == 0): a per-voxel
/// decision turned into the per-point mask, in parallel.
void keepByCell(const VoxelCounts& vc, const std::vector<std::uint8_t>& keepCell, const Mask* active, Mask& keep);

/// counts[grid.index(p)] for every active point p of the cloud.
std::vector<std::uint32_t> countVoxels(const DenseGrid& grid, const FusedCloud& cloud,
                                       const Mask* active);

}  // namespace ghostlab
