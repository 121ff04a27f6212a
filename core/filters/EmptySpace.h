#pragma once
// For every cell of a dense grid, how far (in cells, Chebyshev distance, capped at kCap) the
// nearest occupied cell is: 0 on an occupied cell, D > 0 when the cube of half-width D - 1
// around the cell is empty. A ray walk uses it to jump across empty space in one step
// (walkOccupiedOnRay in GridRay.h) instead of visiting every empty cell.
// Computed exactly, axis by axis: the Chebyshev distance transform is separable,
// d(p) = min over t of max(|p_a - t|, d_previous(p with p_a = t)) per axis a. Along x the
// input is 0 or kCap, so that pass is two sweeps per row; along y and z the minimum over
// |p_a - t| < kCap is taken a whole x-row at a time (byte-wise min and max the compiler
// vectorises).
#include <cstdint>
#include <vector>

#include "core/filters/DenseGrid.h"
#include "core/filters/OccupiedCells.h"

namespace ghostlab {

struct EmptySpace {
  static constexpr std::uint8_t kCap = 8;
  std::vector<std::uint8_t> distance;  // per cell, flat index as DenseGrid

  EmptySpace(const DenseGrid& grid, const OccupiedCells& occupied);
};

}  // namespace ghostlab
