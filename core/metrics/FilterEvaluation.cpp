#include "core/metrics/FilterEvaluation.h"

#include <chrono>

namespace ghostlab {

FilterEvaluation evaluateMask(const Session& session, const std::string& name, const Mask& keep,
                              const LabelLayer& truth, const FloorPlaneStats& before, const FloorPlaneParams& plane) {
  FilterEvaluation ev;
  ev.name = name;
  ev.counts = countGhosts(truth, keep);
  ev.before = before;
  ev.after = measureFloorPlane(session.cloud(), &keep, &truth, plane);
  ev.planeErrorImprovementPct = improvementPctSmaller(before.meanErrorMm, ev.after.meanErrorMm);
  ev.planeAbsErrorImprovementPct = improvementPctSmaller(before.meanAbsErrorMm, ev.after.meanAbsErrorMm);
  ev.planeInlierImprovementPct = improvementPctBigger(before.inlierPct, ev.after.inlierPct);
  return ev;
}

FilterEvaluation evaluateFilter(const Session& session, const Filter& filter, const LabelLayer& truth,
                                const FloorPlaneStats& before, const FloorPlaneParams& plane, Progress* progress) {
  const auto t0 = std::chrono::steady_clock::now();
  const Mask keep = filter.run(session, progress);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  FilterEvaluation ev = evaluateMask(session, filter.name(), keep, truth, before, plane);
  ev.seconds = s;
  ev.pointsPerSecond = s > 0 ? double(session.pointCount()) / s : 0.0;
  return ev;
}

}  // namespace ghostlab
