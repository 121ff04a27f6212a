#include "core/filters/PositionFilter.h"

#include <stdexcept>

#include "core/filters/RobotFrameLoop.h"

namespace ghostlab {

Mask PositionFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (!(params.k > 0.0f)) throw std::invalid_argument("position: k must be > 0");
  if (!(params.sigma >= 0.0f)) throw std::invalid_argument("position: sigma must be >= 0");
  struct Sphere {
    float x, y, z, r2;
  };
  Mask keep = runPerFrame(session, active, [&](std::size_t, const FrameTeam& team) {
    std::vector<Sphere> spheres;
    for (const TeamMatePose& m : team.mates) {
      const RobotBody& b = session.robots[std::size_t(m.robot)].body;
      const float sigma = params.sigma > 0 ? params.sigma : b.footprintRadius();
      const float r = params.k * sigma;
      spheres.push_back({float(m.pose.x), float(m.pose.y), 0.5f * (b.topOfMast() + b.beaconHeight), r * r});
    }
    return [spheres = std::move(spheres)](const float* p) {
      bool keepIt = true;
      for (const Sphere& s : spheres) {
        const float dx = p[0] - s.x, dy = p[1] - s.y, dz = p[2] - s.z;
        keepIt &= dx * dx + dy * dy + dz * dz >= s.r2;
      }
      return keepIt;
    };
  });
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
