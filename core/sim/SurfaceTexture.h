#pragma once
// What a camera sees at a point of a surface: whether there is texture to match on, and
// the colour there. Texture is a fixed function of the surface coordinates (u, v), so the
// same spots are textured in every frame, as on a real wall.
#include <cstdint>

#include "core/sim/Scenario.h"

namespace ghostlab::sim {

struct SurfaceSample {
  bool textured = false;
  Rgb8 colour;
};

/// `surfaceId` decorrelates the speckle of different surfaces.
SurfaceSample sampleSurface(const SurfaceLook& look, float u, float v, std::uint32_t surfaceId);

}  // namespace ghostlab::sim
