#include "core/sim/DepthCamera.h"

#include <algorithm>
#include <cmath>

#include "core/sim/SeedStreams.h"
#include "core/sim/SurfaceTexture.h"

namespace ghostlab::sim {

namespace {
constexpr double kDeg = M_PI / 180.0;
std::uint8_t channel(double v) { return std::uint8_t(std::clamp(std::lround(v), 0l, 255l)); }
}  // namespace

Eigen::Vector3d depthRay(const DepthSpec& spec, int col, int row) {
  const double th = std::tan(0.5 * spec.hfovDeg * kDeg);
  const double tv = th * double(spec.rows) / double(spec.columns);
  const double u = (col + 0.5) / spec.columns * 2.0 - 1.0;  // -1 left edge .. 1 right edge
  const double v = (row + 0.5) / spec.rows * 2.0 - 1.0;     // -1 top .. 1 bottom
  return {1.0, -u * th, -v * tv};
}

Eigen::Matrix3d depthSwing(const DepthSpec& spec, double t) {
  if (spec.motion == DepthSpec::Motion::Fixed || spec.amplitudeDeg == 0.0) return Eigen::Matrix3d::Identity();
  const double a = spec.amplitudeDeg * kDeg * std::sin(2.0 * M_PI * (t / spec.periodSeconds + spec.phase));
  // Nod: positive tilts the camera's x axis up (a rotation of -a about y).
  return spec.motion == DepthSpec::Motion::Pan ? Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix()
                                               : Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}

void scanDepth(const DepthSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out) {
  const Eigen::Matrix3d swing = depthSwing(spec, ctx.stamp);
  const Eigen::Matrix3d R = ctx.sensorPose.linear();
  const Eigen::Vector3d o = ctx.sensorPose.translation();
  const std::size_t n = std::size_t(spec.columns) * std::size_t(spec.rows);
  out.points.reserve(out.points.size() + n, true, false);
  out.truth.reserve(out.truth.size() + n);
  for (int row = 0; row < spec.rows; ++row) {
    for (int col = 0; col < spec.columns; ++col) {
      const Eigen::Vector3d ray = swing * depthRay(spec, col, row);  // base frame, depth 1 along the camera axis
      const double len = ray.norm();
      const Eigen::Vector3d dir = R * (ray / len);
      const RayHit h = ctx.scene.cast(o, dir, spec.maxRange * len, ctx.placements, ctx.self);
      if (!h.hit()) continue;
      const double depth = h.distance / len;
      const double noisy = depth + (spec.depthNoise0 + spec.depthNoise * depth * depth) * clampedNormal(rng);
      appendPoint(out, noisy * ray, labelOf(h));
      const SurfaceSample s = sampleSurface(*h.look, h.u, h.v, h.surfaceId);
      const double shade = 0.55 + 0.45 * std::abs(h.normal.dot(dir));
      out.points.rgb.push_back(channel(s.colour.r * shade));
      out.points.rgb.push_back(channel(s.colour.g * shade));
      out.points.rgb.push_back(channel(s.colour.b * shade));
    }
  }
}

}  // namespace ghostlab::sim
