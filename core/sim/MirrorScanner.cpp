#include "core/sim/MirrorScanner.h"

#include <cmath>

#include "core/sim/SeedStreams.h"

namespace ghostlab::sim {

Eigen::Vector3d mirrorPoint(double r, double t, double f, double d) {
  const double a = r * std::cos(t) - d;
  return {a * std::cos(f) + d, r * std::sin(t), a * std::sin(f)};
}

void mirrorRay(double t, double f, double d, Eigen::Vector3d& origin, Eigen::Vector3d& dir) {
  origin = Eigen::Vector3d(d * (1.0 - std::cos(f)), 0.0, -d * std::sin(f));
  dir = Eigen::Vector3d(std::cos(t) * std::cos(f), std::sin(t), std::cos(t) * std::sin(f));
}

int mirrorBearingCount(const MirrorSpec& s) { return int(std::floor(s.fovDeg / s.stepDeg + 1e-9)) + 1; }
int mirrorAngleCount(const MirrorSpec& s) {
  return int(std::floor((s.mirrorMaxDeg - s.mirrorMinDeg) / s.mirrorStepDeg + 1e-9)) + 1;
}

void scanMirror(const MirrorSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out) {
  const int nt = mirrorBearingCount(spec), nf = mirrorAngleCount(spec);
  const Eigen::Matrix3d R = ctx.sensorPose.linear();
  const std::size_t n = std::size_t(nt) * std::size_t(nf);
  out.points.reserve(out.points.size() + n, false, true);
  out.truth.reserve(out.truth.size() + n);
  constexpr double deg = M_PI / 180.0;
  for (int j = 0; j < nf; ++j) {
    const double f = (spec.mirrorMinDeg + j * spec.mirrorStepDeg) * deg;
    for (int i = 0; i < nt; ++i) {
      const double t = (-0.5 * spec.fovDeg + i * spec.stepDeg) * deg;
      Eigen::Vector3d lo, ld;
      mirrorRay(t, f, spec.mirrorOffset, lo, ld);
      const RayHit h = ctx.scene.cast(ctx.sensorPose * lo, R * ld, spec.maxRange, ctx.placements, ctx.self);
      if (!h.hit()) continue;
      const double r = h.distance + spec.rangeNoise * clampedNormal(rng);
      appendPoint(out, mirrorPoint(r, t, f, spec.mirrorOffset), labelOf(h));
      out.points.intensity.push_back(h.look->reflectance);
    }
  }
}

}  // namespace ghostlab::sim
