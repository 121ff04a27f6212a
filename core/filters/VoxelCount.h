#pragma once
// Points per voxel of a dense grid, counted in parallel (per-thread grids merged, or
// relaxed atomic increments when the grid is too large to copy per thread).
#include <cstdint>
#include <vector>

#include "core/filters/DenseGrid.h"
#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab {

/// counts[grid.index(p)] for every active point p of the cloud.
std::vector<std::uint32_t> countVoxels(const DenseGrid& grid, const FusedCloud& cloud,
                                       const Mask* active);

}  // namespace ghostlab
