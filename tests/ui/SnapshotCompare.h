#pragma once
// The snapshot metric (documented in tests/baselines/README.md): a pixel differs when any of
// its R, G, B channels differs from the baseline by more than `tolerance` (alpha is ignored:
// every backend forces it to 255); a case passes when the fraction of differing pixels is at
// most the case's threshold. Images of different sizes always fail.
#include <algorithm>
#include <cstdlib>

#include "ui/render/RgbaImage.h"

namespace ghostlab::ui::snapshot {

inline constexpr int kDefaultTolerance = 24;

struct ImageDifference {
  bool sameSize = false;
  std::size_t differing = 0;  // pixels over the tolerance
  std::size_t total = 0;      // pixels compared
  int maxChannelDifference = 0;
  RgbaImage diff;  // the baseline dimmed to a third, differing pixels magenta

  double fraction() const { return sameSize ? (total ? double(differing) / double(total) : 0.0) : 1.0; }
};

inline ImageDifference compareImages(const RgbaImage& actual, const RgbaImage& baseline,
                                     int tolerance = kDefaultTolerance) {
  ImageDifference d;
  d.sameSize = actual.width == baseline.width && actual.height == baseline.height &&
               actual.pixels.size() == baseline.pixels.size();
  if (!d.sameSize) return d;
  d.total = std::size_t(actual.width) * actual.height;
  d.diff = baseline;
  for (std::size_t i = 0; i < d.total; ++i) {
    const std::uint8_t* a = actual.pixels.data() + 4 * i;
    const std::uint8_t* b = baseline.pixels.data() + 4 * i;
    std::uint8_t* o = d.diff.pixels.data() + 4 * i;
    int m = 0;
    for (int c = 0; c < 3; ++c) m = std::max(m, std::abs(int(a[c]) - int(b[c])));
    d.maxChannelDifference = std::max(d.maxChannelDifference, m);
    if (m > tolerance) {
      ++d.differing;
      o[0] = 255, o[1] = 0, o[2] = 255;
    } else {
      for (int c = 0; c < 3; ++c) o[c] = std::uint8_t(b[c] / 3);
    }
    o[3] = 255;
  }
  return d;
}

/// Pixels whose R, G or B differ at all (the exact comparison of two renders that must be
/// the same image); every pixel of the larger for images of different sizes.
inline std::size_t differingPixels(const RgbaImage& a, const RgbaImage& b) {
  if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
    return std::max(a.pixels.size(), b.pixels.size()) / 4;
  std::size_t n = 0;
  for (std::size_t i = 0; i + 3 < a.pixels.size(); i += 4)
    n += a.pixels[i] != b.pixels[i] || a.pixels[i + 1] != b.pixels[i + 1] || a.pixels[i + 2] != b.pixels[i + 2];
  return n;
}

}  // namespace ghostlab::ui::snapshot
