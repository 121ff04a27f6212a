#pragma once
// One filter run measured: the mask's ghost counts, the floor plane before and after, the
// improvements, and the time the filter took (wall clock, whatever threads it used).
#include <string>

#include "core/Progress.h"
#include "core/filters/Filter.h"
#include "core/metrics/FloorPlane.h"
#include "core/metrics/GhostCounts.h"

namespace ghostlab {

struct FilterEvaluation {
  std::string name;
  GhostCounts counts;
  FloorPlaneStats before, after;
  double planeErrorImprovementPct = 0;   // of |mean signed error|
  double planeAbsErrorImprovementPct = 0;
  double planeInlierImprovementPct = 0;  // of inliers %
  double seconds = 0;
  double pointsPerSecond = 0;
};

/// Runs the filter on the session (timed) and measures its mask against `truth`.
/// `before` is the unfiltered cloud's floor plane (measureFloorPlane with keep = null),
/// computed once by the caller for a table of filters.
FilterEvaluation evaluateFilter(const Session& session, const Filter& filter, const LabelLayer& truth,
                                const FloorPlaneStats& before, const FloorPlaneParams& plane,
                                Progress* progress = nullptr);

/// Measures a mask already computed (seconds left 0).
FilterEvaluation evaluateMask(const Session& session, const std::string& name, const Mask& keep,
                              const LabelLayer& truth, const FloorPlaneStats& before, const FloorPlaneParams& plane);

}  // namespace ghostlab
