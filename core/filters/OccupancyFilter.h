#pragma once
// GhostLab's free-space carving filter, on seed 2's occupancy idea: every point is a ray
// from its frame's sensor origin (FrameMeta::sensorPose). A voxel gains `hit` for each
// frame that has a point in it and `miss` for each ray that passes through it; a point is
// removed when its voxel's total falls below `threshold`: something was there once (a
// team-mate driving by) and later rays saw through it. The counts live in a dense grid over
// the cloud, not a hash map (OccupancyList is the hash-map form of the same update).
//
// Grazing rays (a far floor point seen at a shallow angle) would carve the surface cells
// they skim just before their end: each ray stops where it comes within `clearance` of its
// end cell's surface plane (normal from the occupied cells around it), i.e. clearance /
// |cos| of the ray and the normal before its end, at most 10 clearances.
// Rays of one frame ending in the same voxel are cast once (as OctoMap's insertPointCloud
// merges a scan's end cells), from the first such point.
#include "core/filters/Filter.h"

namespace ghostlab {

struct OccupancyParams {
  float resolution = 0.05f;  // voxel edge (m)
  float hit = 0.85f;         // log-odds per frame with a point in the voxel
  float miss = -0.4f;        // log-odds per ray passing through the voxel
  float threshold = 0.0f;    // remove a point when its voxel's log-odds < threshold
  float clearance = 0.1f;    // rays stop this far (m) from their end's surface
};

class OccupancyFilter : public FilterWith<OccupancyParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "occupancy"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<OccupancyFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
};

}  // namespace ghostlab
