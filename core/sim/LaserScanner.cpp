#include "core/sim/LaserScanner.h"

#include <cmath>

#include "core/sim/SeedStreams.h"

namespace ghostlab::sim {

int laserBeamCount(const LaserSpec& spec) {
  return int(std::floor(spec.fovDeg / spec.stepDeg + 1e-9)) + 1;
}

double laserBearing(const LaserSpec& spec, int i) {
  return (-0.5 * spec.fovDeg + i * spec.stepDeg) * M_PI / 180.0;
}

void scanLaser(const LaserSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out) {
  const int n = laserBeamCount(spec);
  const Eigen::Matrix3d R = ctx.sensorPose.linear();
  const Eigen::Vector3d o = ctx.sensorPose.translation();
  out.points.reserve(out.points.size() + std::size_t(n), false, true);
  out.truth.reserve(out.truth.size() + std::size_t(n));
  for (int i = 0; i < n; ++i) {
    const double a = laserBearing(spec, i);
    const Eigen::Vector3d local(std::cos(a), std::sin(a), 0.0);
    const RayHit h = ctx.scene.cast(o, R * local, spec.maxRange, ctx.placements, ctx.self);
    if (!h.hit()) continue;
    const double r = h.distance + spec.rangeNoise * clampedNormal(rng);
    appendPoint(out, r * local, labelOf(h));
    out.points.intensity.push_back(h.look->reflectance);
  }
}

}  // namespace ghostlab::sim
