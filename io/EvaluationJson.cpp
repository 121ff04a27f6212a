#include "io/EvaluationJson.h"

namespace ghostlab::io {

nlohmann::json floorPlaneJson(const FloorPlaneStats& p) {
  return {{"found", p.found},
          {"normal", {p.plane.normal.x(), p.plane.normal.y(), p.plane.normal.z()}},
          {"offset_m", p.plane.offset},
          {"mean_error_mm", p.meanErrorMm},
          {"mean_abs_error_mm", p.meanAbsErrorMm},
          {"inliers", p.inliers},
          {"inliers_pct", p.inlierPct},
          {"ghost_inliers_pct", p.ghostInlierPct}};
}

nlohmann::json evaluationJson(const FilterEvaluation& e) {
  const GhostCounts& c = e.counts;
  return {{"points", c.points},
          {"removed", c.removed},
          {"ghost_points", c.ghosts},
          {"ghosts_removed", c.ghostsRemoved},
          {"static_points", c.others},
          {"other_removed", c.othersRemoved},
          {"ghosts_removed_pct", c.ghostsRemovedPct()},
          {"other_removed_pct", c.otherRemovedPct()},
          {"filtered_pct", c.filteredPct()},
          {"sa", c.sa()},
          {"da", c.da()},
          {"aa", c.aa()},
          {"ha", c.ha()},
          {"plane_error_improvement_pct", e.planeErrorImprovementPct},
          {"plane_abs_error_improvement_pct", e.planeAbsErrorImprovementPct},
          {"plane_inlier_improvement_pct", e.planeInlierImprovementPct},
          {"plane", {{"before", floorPlaneJson(e.before)}, {"after", floorPlaneJson(e.after)}}},
          {"seconds", e.seconds},
          {"points_per_second", e.pointsPerSecond}};
}

}  // namespace ghostlab::io
