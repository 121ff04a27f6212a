#pragma once
// The occupancy filter's self-calibration (OccupancyParams::autoCalibrate): voxel size, end
// margin and free-crossing threshold derived from the data instead of constants fitted to
// one team's sensors. Measured on up to `sampleFrames` frames spread over the log:
// - single plane or image: a frame whose sensor-frame points have a smallest principal
//   spread below 1e-3 of the largest, on a plane through the sensor origin (within 2 cm),
//   is one scan plane (a 2-D laser, tilted or not); the log is planar when half its frames are;
// - spacing along scan lines: the median distance between consecutive points of a frame
//   (its recording order) that lie on one surface (ranges within 10 %);
// - spacing across scan lines: single planes: the median move of a robot's sensor between
//   its consecutive frames (the plane sweeps the room as the robot drives); images: the
//   spacing along lines (rows and columns are alike);
// - range noise: on planar patches, the deviation along the ray of each point from the
//   midpoint of its neighbours on the scan line (triples that are nearly straight, so
//   curvature does not count); sigma = 1.4826 MAD / sqrt(1.5).
// Rules (documented in `ghostlab filter --help` too; tuned on family seeds 1-99 only):
//   resolution      = clamp(1.2 x along-line spacing, 0.04, 0.08) m
//   clearance       = max(resolution + 4 sigma, 2 resolution)  (a surface's scatter never carves it)
//   hits_per_robot  = 1: hits count the robots that hit a cell, not their frames (a team-mate
//                     parked in view for many frames is one piece of evidence)
//   hit             = 0.85 (scan planes: 3 frames seeing through per robot that hit, with
//                     miss -0.4) or 2.0 (images: 5 frames; images cross a cell far more often)
//   min_frames      = 2
//   unknown pose    = 3 cm, 1 deg for frames with no covariance (the benchmark layout)
// The spacing across lines is measured and reported but no rule uses it yet.
#include <string>

#include "core/filters/OccupancyFilter.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab {

struct OccupancyCalibration {
  // What was measured.
  double planarShare = 0;      // frames that are one scan plane
  double alongSpacing = 0;     // m
  double acrossSpacing = 0;    // m
  double rangeNoise = 0;       // m (sigma)
  std::size_t framesMeasured = 0;
  // What was chosen.
  OccupancyParams params;
  /// One line: "voxel 0.050 m, clearance 0.080 m, min frames 2 (images; along 2.1 cm,
  /// across 2.1 cm, noise 4.0 mm)".
  std::string describe() const;
};

/// The calibrated parameters: `base` with resolution, clearance, maxStop and minFrames
/// replaced by the rules above.
OccupancyCalibration calibrateOccupancy(const Session& session, const OccupancyParams& base,
                                        std::size_t sampleFrames = 400);

}  // namespace ghostlab
