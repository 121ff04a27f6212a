#pragma once
// SICK LMS-200-like 2-D laser: beams fanned over `fovDeg` in the sensor's x-y plane,
// centred on +x; the mount tilts that plane, and the robot's motion sweeps it over the room.
#include <random>

#include "core/sim/ScanContext.h"

namespace ghostlab::sim {

int laserBeamCount(const LaserSpec& spec);
/// Bearing of beam i (radians), from -fov/2 to +fov/2.
double laserBearing(const LaserSpec& spec, int i);
/// Appends the frame's returns (sensor frame, intensity = reflectance, beacons 1).
void scanLaser(const LaserSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out);

}  // namespace ghostlab::sim
