#pragma once
// GhostLab's free-space carving filter, on seed 2's occupancy idea: every point is a ray
// from its frame's sensor origin (FrameMeta::sensorPose). Per voxel, the filter counts the
// frames with a point in it (hits) and the other frames whose rays pass through it (misses:
// frames, not rays, so one frame's many rays through a cell are one piece of evidence, and
// a frame that both hits and sees through a cell says nothing about it). A voxel's log-odds
// is hits * hit + misses * miss; its points are removed when that falls below `threshold`
// and at least `minFrames` frames saw through it: something was there once (a team-mate
// driving by) and later, independent views saw through it. Cells hit by many frames (walls,
// floor) need as many views through them to go.
//
// What must not carve static surfaces:
// - grazing rays (a far floor point seen at a shallow angle) skim the surface cells just
//   before their end, and the registration error between frames (pose covariance times
//   range) moves a surface by a few centimetres from one frame to the next. Each ray stops
//   short of its end by s = (clearance + poseSigmas * sigma(range)) / |cos a|, a the angle
//   between the ray and its end cell's surface normal (from the occupied cells around it),
//   sigma(range) = sqrt(largest eigenvalue of the frame's x-y covariance) + range * sigma_theta;
//   s is at most maxStop.
// Rays of one frame ending in the same voxel are cast once (as OctoMap's insertPointCloud
// merges a scan's end cells), from the first such point.
//
// Speed: a dense bit grid of the occupied cells over the cloud's bounds (in cache), compact
// ids for the per-cell counts, a DDA that jumps across empty space (a capped Chebyshev
// distance to the nearest occupied cell, EmptySpace.h; walkOccupiedOnRay in GridRay.h), and
// frames in parallel with per-thread counts merged at the end.
#include "core/filters/Filter.h"

namespace ghostlab {

struct OccupancyParams {
  float resolution = 0.05f;  // voxel edge (m)
  float hit = 0.85f;         // log-odds per frame with a point in the voxel
  float miss = -0.4f;        // log-odds per other frame whose rays pass through the voxel
  float threshold = 0.0f;    // remove a voxel's points when its log-odds < threshold ...
  int minFrames = 2;         // ... and at least this many frames saw through it
  float clearance = 0.1f;    // rays stop this far (m) from their end's surface ...
  float poseSigmas = 2.0f;   // ... plus this many SDs of the frame's pose error at the ray's range
  float maxStop = 1.0f;      // ... at most this far (m) before their end
  /// 1: derive resolution, clearance and minFrames from the data (OccupancyCalibration.h)
  /// in place of the values above; 0: use them as given.
  int autoCalibrate = 0;
  /// 1: a voxel's hits are the robots that hit it, not their frames (a team-mate parked in
  /// front of a robot for many frames is one piece of evidence, as is a wall).
  int hitsPerRobot = 0;
  /// The pose error (m, deg) assumed for frames whose covariance is zero (a log that gives
  /// none, as the benchmark layout); 0 = none.
  float unknownPoseXY = 0.0f;
  float unknownPoseThetaDeg = 0.0f;
};

class OccupancyFilter : public FilterWith<OccupancyParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "occupancy"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<OccupancyFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
  std::string choices(const Session& session) const override;
};

}  // namespace ghostlab
