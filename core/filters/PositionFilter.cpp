#include "core/filters/PositionFilter.h"
#include "core/SimdClones.h"

#include <stdexcept>

#include "core/filters/RobotFrameLoop.h"

namespace ghostlab {

namespace {

struct Sphere {
  float x, y, z, r2;
};

// keep[j] = 0 for the points of one block inside any sphere: de-interleaved so the
// per-sphere loop vectorises; built for AVX2 as well as the baseline.
GHOSTLAB_AVX2_CLONES
void keepOutsideSpheres(const float* xyz, std::size_t n, const Sphere* spheres, std::size_t ns, std::uint8_t* keep) {
  alignas(64) float px[kFrameBlock], py[kFrameBlock], pz[kFrameBlock];
  alignas(64) std::uint8_t out[kFrameBlock];
  splitBlock(xyz, n, px, py, pz, out);
  for (std::size_t k = 0; k < ns; ++k) {
    const Sphere s = spheres[k];
    for (std::size_t j = 0; j < n; ++j) {
      const float dx = px[j] - s.x, dy = py[j] - s.y, dz = pz[j] - s.z;
      out[j] &= std::uint8_t(dx * dx + dy * dy + dz * dz >= s.r2);
    }
  }
  for (std::size_t j = 0; j < n; ++j) keep[j] = out[j];
}

}  // namespace

Mask PositionFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (!(params.k > 0.0f)) throw std::invalid_argument("position: k must be > 0");
  if (!(params.sigma >= 0.0f)) throw std::invalid_argument("position: sigma must be >= 0");
  Mask keep = runPerFrameBlocks(session, active, [&](std::size_t, const FrameTeam& team) {
    std::vector<Sphere> spheres;
    for (const TeamMatePose& m : team.mates) {
      const RobotBody& b = session.robots[std::size_t(m.robot)].body;
      const float sigma = params.sigma > 0 ? params.sigma : b.footprintRadius();
      const float r = params.k * sigma;
      // About the body's centre, which an estimated body may place off the pose (its sensor's).
      const Pose2 centre = m.pose.compose({b.centre.x(), b.centre.y(), 0.0});
      spheres.push_back({float(centre.x), float(centre.y), 0.5f * (b.topOfMast() + b.beaconHeight), r * r});
    }
    return spheres;
  }, keepOutsideSpheres);
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
