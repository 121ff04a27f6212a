#pragma once
// The rotating-mirror 3-D scanner of seed 2: an LMS-200 fan (bearing t) reflected by a
// mirror whose axis is the line x = d, z = 0 of the sensor frame; the mirror tilts the fan
// plane to angle f. A return at range r is at (DESIGN.md item 9; the seed prints sin t in
// the z line, sin f is the geometry)
//   x = (r cos t - d) cos f + d,  y = r sin t,  z = (r cos t - d) sin f.
// That is the scanner's flat fan point (r cos t, r sin t, 0) rotated by f about the
// mirror axis, so the ray starts at the rotated scanner origin
//   (d (1 - cos f), 0, -d sin f) with direction (cos t cos f, sin t, cos t sin f);
// the simulator casts that ray and converts its range with the equations above.
#include <random>

#include "core/sim/ScanContext.h"

namespace ghostlab::sim {

Eigen::Vector3d mirrorPoint(double r, double t, double f, double d);
/// The ray of bearing t at mirror angle f: origin and unit direction, sensor frame.
void mirrorRay(double t, double f, double d, Eigen::Vector3d& origin, Eigen::Vector3d& dir);
int mirrorBearingCount(const MirrorSpec& spec);
int mirrorAngleCount(const MirrorSpec& spec);
/// Appends one full 3-D scan (sensor frame, intensity = reflectance, beacons 1).
void scanMirror(const MirrorSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out);

}  // namespace ghostlab::sim
