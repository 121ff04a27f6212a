#pragma once
// The floor plane by seeded RANSAC over the kept points (seed 1's plane metrics).
// Heights are along the session's up (Session::up: z for robot teams, -y for a depth
// camera's optical frame). Candidates: kept points within `band` metres above the lowest
// kept points (the 0.1 % quantile of height, so a stray point below the floor does not move
// the band), planes within `maxTiltDeg` of horizontal. The plane is ax + by + cz - d = 0
// with (a, b, c) a unit normal pointing UP ((a, b, c) . up > 0). Sign convention of the error: e(p) = a x + b y + c z - d, in mm,
// positive for a point ABOVE the plane. Inliers are kept points with |e| <= threshold,
// measured against RANSAC's best 3-point model (not the least-squares refit, whose mean
// signed error would be zero by construction).
//   mean error      = mean of e over the inliers (mm, signed)
//   inliers %       = inliers / kept points
//   ghost inliers % = inliers labelled ghost / inliers
#include <cstddef>

#include "core/metrics/PlaneFit.h"
#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"
#include "core/model/WorldUp.h"

namespace ghostlab {

struct FloorPlaneParams {
  PlaneFitParams fit{1000, 0.01f, 1, 65536, 15.0f};
  float band = 0.3f;  // candidates this far above the floor's lowest points (m)
  /// The session's up (Session::up): "above", "horizontal" and the normal's sign follow it.
  UpConvention up = UpConvention::ZUp;
};

struct FloorPlaneStats {
  bool found = false;
  Plane plane;                  // the model the errors are measured against
  std::size_t kept = 0, inliers = 0, ghostInliers = 0;
  double meanErrorMm = 0;       // signed, see above
  double meanAbsErrorMm = 0;
  double inlierPct = 0;
  double ghostInlierPct = 0;
};

/// keep may be null (all points); truth may be null or empty (ghost inliers then 0).
FloorPlaneStats measureFloorPlane(const FusedCloud& cloud, const Mask* keep, const LabelLayer* truth,
                                  const FloorPlaneParams& params);

/// % improvement of a "smaller is better" magnitude: (|before| - |after|) / |before| * 100.
double improvementPctSmaller(double before, double after);
/// % improvement of a "bigger is better" quantity: (after - before) / before * 100.
double improvementPctBigger(double before, double after);

}  // namespace ghostlab
