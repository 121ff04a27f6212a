#include "core/filters/DirectionFilter.h"
#include "core/SimdClones.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/filters/RobotFrameLoop.h"

namespace ghostlab {

namespace {

struct Cone {
  float ax, ay, az;  // apex (R1's sensor)
  float ux, uy, uz;  // unit direction to R2
  float reach;       // max projection along L
  float tan2;        // tan^2 of the half-angle
};

// keep[j] = 0 for the points of one block inside any cone: de-interleaved so the per-cone
// loop vectorises; built for AVX2 as well as the baseline.
GHOSTLAB_AVX2_CLONES
void keepOutsideCones(const float* xyz, std::size_t n, const Cone* cones, std::size_t nc, std::uint8_t* keep) {
  alignas(64) float px[kFrameBlock], py[kFrameBlock], pz[kFrameBlock];
  alignas(64) std::uint8_t out[kFrameBlock];
  splitBlock(xyz, n, px, py, pz, out);
  for (std::size_t k = 0; k < nc; ++k) {
    const Cone c = cones[k];
    for (std::size_t j = 0; j < n; ++j) {
      const float vx = px[j] - c.ax, vy = py[j] - c.ay, vz = pz[j] - c.az;
      const float s = vx * c.ux + vy * c.uy + vz * c.uz;     // d_r(p_L)
      const float d2 = vx * vx + vy * vy + vz * vz - s * s;  // d(p, L)^2
      const bool inside = (s > 0.0f) & (s <= c.reach) & (d2 <= s * s * c.tan2);
      out[j] &= std::uint8_t(!inside);
    }
  }
  for (std::size_t j = 0; j < n; ++j) keep[j] = out[j];
}

}  // namespace

Mask DirectionFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (!(params.halfAngleDeg > 0.0f && params.halfAngleDeg < 90.0f))
    throw std::invalid_argument("direction: half_angle_deg must be in (0, 90)");
  const float tanHa = std::tan(params.halfAngleDeg * float(M_PI) / 180.0f);
  const float tan2 = tanHa * tanHa;
  Mask keep = runPerFrameBlocks(session, active, [&](std::size_t, const FrameTeam& team) {
    std::vector<Cone> cones;
    const Eigen::Vector3f a = team.sensorOrigin;
    for (const TeamMatePose& m : team.mates) {
      const RobotBody& b = session.robots[std::size_t(m.robot)].body;
      const Eigen::Vector3f c(float(m.pose.x), float(m.pose.y), 0.5f * (b.topOfMast() + b.beaconHeight));
      const Eigen::Vector3f d = c - a;
      const float len = d.norm();
      if (!(len > 1e-6f)) continue;
      const Eigen::Vector3f u = d / len;
      const float reach = params.beyond < 0 ? std::numeric_limits<float>::infinity() : len + params.beyond;
      cones.push_back({a.x(), a.y(), a.z(), u.x(), u.y(), u.z(), reach, tan2});
    }
    return cones;
  }, keepOutsideCones);
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
