#pragma once
// Dead reckoning that drifts as real odometry does: a per-robot distance scale error and a
// per-robot heading drift per metre (systematic, drawn once), plus random noise on every
// increment that grows with the square root of the distance.
#include <random>

#include "core/model/Pose2.h"
#include "core/sim/Scenario.h"

namespace ghostlab::sim {

class DriftingOdometry {
 public:
  DriftingOdometry(const OdometrySpec& spec, const Pose2& start, std::mt19937_64 rng);

  /// Integrates the true motion from `from` to `to` (a short step along the track).
  void move(const Pose2& from, const Pose2& to);
  const Pose2& pose() const { return pose_; }
  double scaleError() const { return scale_; }
  double driftPerMetre() const { return drift_; }  // rad per m

 private:
  OdometrySpec spec_;
  Pose2 pose_;
  std::mt19937_64 rng_;
  double scale_ = 0, drift_ = 0;
};

}  // namespace ghostlab::sim
