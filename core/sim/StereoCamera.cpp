#include "core/sim/StereoCamera.h"

#include <algorithm>
#include <cmath>

#include "core/sim/SeedStreams.h"
#include "core/sim/SurfaceTexture.h"

namespace ghostlab::sim {

namespace {
double halfTanH(const StereoSpec& s) { return std::tan(0.5 * s.hfovDeg * M_PI / 180.0); }
double halfTanV(const StereoSpec& s) { return halfTanH(s) * double(s.rows) / double(s.columns); }
std::uint8_t channel(double v) { return std::uint8_t(std::clamp(std::lround(v), 0l, 255l)); }
}  // namespace

Eigen::Vector3d stereoRay(const StereoSpec& spec, int col, int row) {
  const double u = (col + 0.5) / spec.columns * 2.0 - 1.0;  // -1 left edge .. 1 right edge
  const double v = (row + 0.5) / spec.rows * 2.0 - 1.0;     // -1 top .. 1 bottom
  return {1.0, -u * halfTanH(spec), -v * halfTanV(spec)};
}

double stereoVerticalFovDeg(const StereoSpec& spec) {
  return 2.0 * std::atan(halfTanV(spec)) * 180.0 / M_PI;
}

void scanStereo(const StereoSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out) {
  const Eigen::Matrix3d R = ctx.sensorPose.linear();
  const Eigen::Vector3d o = ctx.sensorPose.translation();
  const std::size_t n = std::size_t(spec.columns) * std::size_t(spec.rows);
  out.points.reserve(out.points.size() + n, true, false);
  out.truth.reserve(out.truth.size() + n);
  std::uniform_int_distribution<int> jitter(-6, 6);
  for (int row = 0; row < spec.rows; ++row) {
    for (int col = 0; col < spec.columns; ++col) {
      const Eigen::Vector3d ray = stereoRay(spec, col, row);
      const double len = ray.norm();
      const Eigen::Vector3d dir = R * (ray / len);
      // Range along the ray that reaches maxRange of depth.
      const RayHit h = ctx.scene.cast(o, dir, spec.maxRange * len, ctx.placements, ctx.self);
      if (!h.hit()) continue;
      const SurfaceSample s = sampleSurface(*h.look, h.u, h.v, h.surfaceId);
      if (!s.textured) continue;
      const double depth = h.distance / len;
      const double noisy = depth + spec.depthNoise * depth * depth * clampedNormal(rng);
      appendPoint(out, noisy * ray, labelOf(h));
      const double shade = 0.55 + 0.45 * std::abs(h.normal.dot(dir));
      out.points.rgb.push_back(channel(s.colour.r * shade + jitter(rng)));
      out.points.rgb.push_back(channel(s.colour.g * shade + jitter(rng)));
      out.points.rgb.push_back(channel(s.colour.b * shade + jitter(rng)));
    }
  }
}

}  // namespace ghostlab::sim
