#include "core/model/PoseError.h"

#include <cmath>

namespace ghostlab {

namespace {

struct Accumulator {
  std::size_t n = 0;
  double sum = 0, sumSq = 0, sumHeading = 0;
  void add(const Pose2& p, const Pose2& truth) {
    const double d = p.distanceTo(truth);
    ++n;
    sum += d;
    sumSq += d * d;
    sumHeading += std::abs(Pose2::wrapAngle(p.theta - truth.theta)) * 180.0 / M_PI;
  }
  PoseErrorStats stats() const {
    PoseErrorStats s;
    s.frames = n;
    if (n > 0) {
      s.meanPosition = sum / double(n);
      s.rmsPosition = std::sqrt(sumSq / double(n));
      s.meanHeadingDeg = sumHeading / double(n);
    }
    return s;
  }
};

}  // namespace

PoseErrorReport poseError(const Session& session) {
  const std::size_t robots = session.robots.size();
  std::vector<Accumulator> odo(robots), est(robots);
  Accumulator odoAll, estAll;
  for (const Frame& f : session.frames()) {
    const FrameMeta& m = f.meta;
    if (!m.truth || m.robot < 0 || std::size_t(m.robot) >= robots) continue;
    odo[std::size_t(m.robot)].add(m.odometry, *m.truth);
    est[std::size_t(m.robot)].add(m.estimate, *m.truth);
    odoAll.add(m.odometry, *m.truth);
    estAll.add(m.estimate, *m.truth);
  }
  PoseErrorReport r;
  for (std::size_t i = 0; i < robots; ++i) r.robots.push_back({int(i), odo[i].stats(), est[i].stats()});
  r.odometry = odoAll.stats();
  r.estimate = estAll.stats();
  return r;
}

}  // namespace ghostlab
