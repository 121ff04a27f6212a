#include "io/ros/FrameCloudLayout.h"

#include <cstring>

namespace ghostlab::io {

void packFramePoints(const Session& s, const Frame& f, bool labels, std::uint8_t* out) {
  const FusedCloud& cloud = s.cloud();
  const std::uint32_t step = framePointStep(labels);
  for (std::size_t k = 0; k < f.count; ++k) {
    const std::size_t gi = f.offset + k;
    std::uint8_t* p = out + k * step;
    std::memcpy(p, f.localXyz.data() + 3 * k, 12);
    const std::uint32_t rgb = (std::uint32_t(cloud.rgb[3 * gi]) << 16) | (std::uint32_t(cloud.rgb[3 * gi + 1]) << 8) |
                              std::uint32_t(cloud.rgb[3 * gi + 2]);
    std::memcpy(p + 12, &rgb, 4);
    const float intensity = cloud.intensityAt(gi);
    std::memcpy(p + 16, &intensity, 4);
    if (labels) p[20] = s.truth().codes[gi];
  }
}

}  // namespace ghostlab::io
