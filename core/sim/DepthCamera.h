#pragma once
// Depth camera (time-of-flight or structured light) as a pinhole grid of rays along the
// sensor's +x (y left, z up in the image): unlike stereo it returns a point on every surface,
// textured or not, with depth noise sigma = depthNoise0 + depthNoise * depth^2 and the
// surface's colour. A pan or tilt unit may swing the camera about the mount's z axis (pan)
// or y axis (nod) with the frame's time; the points are reported in the unit's base frame
// (the mount), so the frame's sensor pose stays body pose * mount and every ray still starts
// at the sensor origin.
#include <random>

#include "core/sim/ScanContext.h"

namespace ghostlab::sim {

/// Ray through the centre of grid cell (col, row) of the unswung camera, its x (depth) 1.
Eigen::Vector3d depthRay(const DepthSpec& spec, int col, int row);
/// Rotation of the camera in the unit's base frame at time t (identity for a fixed camera).
Eigen::Matrix3d depthSwing(const DepthSpec& spec, double t);
/// Appends the frame's points (unit base frame = sensor frame) with colour.
void scanDepth(const DepthSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out);

}  // namespace ghostlab::sim
