#include "core/sim/DriftingOdometry.h"

#include <cmath>

namespace ghostlab::sim {

DriftingOdometry::DriftingOdometry(const OdometrySpec& spec, const Pose2& start, std::mt19937_64 rng)
    : spec_(spec), pose_(start), rng_(rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  scale_ = spec.scaleSigma * n(rng_);
  drift_ = spec.driftDegPerMetreSigma * M_PI / 180.0 * n(rng_);
}

void DriftingOdometry::move(const Pose2& from, const Pose2& to) {
  const Pose2 u = from.between(to);
  const double dist = std::hypot(u.x, u.y);
  std::normal_distribution<double> n(0.0, 1.0);
  const double root = std::sqrt(dist);
  Pose2 m;
  m.x = u.x * (1.0 + scale_) + spec_.transNoise * root * n(rng_);
  m.y = u.y * (1.0 + scale_) + spec_.transNoise * root * n(rng_);
  // Turning in place also blurs the heading (0.2 m of noise-equivalent travel per radian).
  const double rotRoot = std::sqrt(dist + 0.2 * std::abs(u.theta));
  m.theta = u.theta + drift_ * dist + spec_.rotNoiseDeg * M_PI / 180.0 * rotRoot * n(rng_);
  pose_ = pose_.compose(m);
}

}  // namespace ghostlab::sim
