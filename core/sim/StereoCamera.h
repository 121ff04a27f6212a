#pragma once
// Bumblebee-2-like stereo RGB-D camera as a pinhole grid of rays along the sensor's +x
// (y left, z up in the image). It returns a point only where the surface is textured (stereo
// needs something to match), with depth noise sigma = depthNoise * depth^2, and the
// surface's colour, shaded by the angle of incidence.
#include <random>

#include "core/sim/ScanContext.h"

namespace ghostlab::sim {

/// Ray through the centre of grid cell (col, row), scaled so its x (depth) is 1.
Eigen::Vector3d stereoRay(const StereoSpec& spec, int col, int row);
double stereoVerticalFovDeg(const StereoSpec& spec);
/// Appends the frame's points (sensor frame) with colour.
void scanStereo(const StereoSpec& spec, const ScanContext& ctx, std::mt19937_64& rng, FrameData& out);

}  // namespace ghostlab::sim
