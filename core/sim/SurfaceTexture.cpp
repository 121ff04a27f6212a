#include "core/sim/SurfaceTexture.h"

#include <cmath>

#include "core/sim/SeedStreams.h"

namespace ghostlab::sim {

SurfaceSample sampleSurface(const SurfaceLook& look, float u, float v, std::uint32_t surfaceId) {
  const float cell = look.cell > 0 ? look.cell : 1.0f;
  const auto iu = static_cast<std::int64_t>(std::floor(u / cell));
  const auto iv = static_cast<std::int64_t>(std::floor(v / cell));
  SurfaceSample s;
  switch (look.texture) {
    case TextureKind::Plain:
      s.textured = false;
      s.colour = look.colour;
      break;
    case TextureKind::Checker:
      s.textured = true;
      s.colour = ((iu + iv) & 1) ? look.colour2 : look.colour;
      break;
    case TextureKind::Speckle: {
      const std::uint64_t h =
          mix64((std::uint64_t(iu) * 0x100000001B3ull) ^ (std::uint64_t(iv) << 21) ^
                (std::uint64_t(surfaceId) << 48));
      const double r = double(h >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
      s.textured = r < look.density;
      s.colour = s.textured ? look.colour2 : look.colour;
      break;
    }
  }
  return s;
}

}  // namespace ghostlab::sim
