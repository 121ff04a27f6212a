#pragma once
// The review mode's clusters: the disputed points of a merge (ReviewState::points) grouped
// into connected pieces, two points connected when they lie within `radius` of each other
// (flood fill over a voxel hash of the disputed points only), largest first.
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/model/FusedCloud.h"

namespace ghostlab::labels {

struct DisputeCluster {
  std::vector<std::uint32_t> members;  // indices into the disputed points, ascending
  Eigen::AlignedBox3f box;             // their bounds, for the camera to frame
};

/// Clusters of `points` (fused-point indices, each < cloud.size()), largest first (ties:
/// the one with the lower first member). Throws std::invalid_argument for a radius that is
/// not positive or a point outside the cloud.
std::vector<DisputeCluster> clusterDisputes(const FusedCloud& cloud, const std::vector<std::uint32_t>& points,
                                            float radius);

}  // namespace ghostlab::labels
