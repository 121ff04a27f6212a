#pragma once
// Automatic spotlight (SPF) construction, paper Sec. 4.2: around each robot take n horizontal
// slices (wedges of the given angle and thickness w at sensor height, spaced equally in
// azimuth) and n vertical slices (slabs of thickness w through the robot, each split into a
// downward and an upward wedge of the given angle about the vertical). In each slice the d %
// most distant points bound one box. GhostLab's reading of "bound a region" (the paper gives
// no more): the box's thin axis (x or y for a horizontal slice, whichever the distant points
// spread least along; z for a vertical one) spans the 5th to 95th percentile of those points
// plus padding, and its other two axes span the whole cloud, so one slice's box covers its
// whole wall, floor or ceiling. Boxes on the same axis whose thin ranges overlap are merged.
// Slices are taken at several positions of each robot (evenly spaced frames).
#include <Eigen/Geometry>
#include <vector>

#include "core/filters/VfaParams.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab {

std::vector<Eigen::AlignedBox3f> buildSpotlights(const Session& session, const SpotlightParams& params,
                                                 const Mask* active = nullptr);

/// Throws std::invalid_argument naming the field when a parameter is out of range.
void validate(const SpotlightParams& params);

}  // namespace ghostlab
