#pragma once
// "Grow": extends a selection to the shown points connected to it, where two points are
// connected when they lie within a radius of each other (flood fill over a voxel hash).
#include <cstddef>

#include "core/select/PointSet.h"
#include "core/select/Selection.h"

namespace ghostlab::select {

/// Adds to `selection` every shown point reachable from it through steps of at most
/// `radius` metres; maxSteps > 0 stops after that many rings, 0 grows to the whole
/// connected component. Returns the number of points added. Throws std::invalid_argument
/// for a non-positive radius or a selection of another size than `points`.
std::size_t growSelection(const PointSet& points, Selection& selection, float radius, int maxSteps = 0);

}  // namespace ghostlab::select
