#pragma once
// The fast exhaustive search: the best pose of the same grid and the same score as
// searchPlain (PoseSearch.h), found by branch and bound instead of scoring every pose.
//  - Each heading's rotated scan cells are computed once (precomputed rotations).
//  - A block of 2^L x 2^L translations is bounded from above by scoring the scan against
//    the map max-pooled over 2^L x 2^L cells: a cell of the scan can hit an occupied cell
//    for some translation of the block only if the pooled cell is occupied, so the bound
//    is never below the block's best score (admissible).
//  - Blocks are refined best-bound first; a block is dropped when its bound is below the
//    best score found, or equal to it while every pose in it loses the tie-break, so the
//    pose returned is exactly searchPlain's best, ties included.
// Headings are searched in parallel (TBB).
#include <vector>

#include "core/mapping/PoseSearch.h"

namespace ghostlab {

/// Best pose only: SearchResult::surface and volume stay empty; `evaluated` counts the
/// blocks bounded plus the poses scored.
SearchResult searchFast(const CrossSectionGrid& map, const std::vector<Eigen::Vector2d>& scan,
                        const SearchWindow& window);

}  // namespace ghostlab
