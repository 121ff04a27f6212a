#include "core/analysis/ColourHistogram.h"

#include <algorithm>
#include <stdexcept>

namespace ghostlab {

int ColourHistogram::planeIndex(int a, int b) {
  if (a == 0 && b == 1) return 0;
  if (a == 0 && b == 2) return 1;
  if (a == 1 && b == 2) return 2;
  throw std::invalid_argument("colour histogram: a plane is two channels a < b out of 0, 1, 2");
}

ColourHistogram::ColourHistogram(const FusedCloud& cloud, int bins, const Mask* only) : bins_(bins) {
  if (bins < 1 || bins > 256) throw std::invalid_argument("colour histogram: bins must be in 1..256");
  if (only && only->size() != cloud.size())
    throw std::invalid_argument("colour histogram: mask and cloud differ in length");
  channel_.assign(3, std::vector<std::size_t>(std::size_t(bins), 0));
  plane_.assign(3, std::vector<std::size_t>(std::size_t(bins) * std::size_t(bins), 0));
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (only && !(*only)[i]) continue;
    ++points_;
    const int r = binOf(cloud.rgb[3 * i]), g = binOf(cloud.rgb[3 * i + 1]), b = binOf(cloud.rgb[3 * i + 2]);
    ++channel_[0][std::size_t(r)];
    ++channel_[1][std::size_t(g)];
    ++channel_[2][std::size_t(b)];
    ++plane_[0][std::size_t(r * bins + g)];
    ++plane_[1][std::size_t(r * bins + b)];
    ++plane_[2][std::size_t(g * bins + b)];
  }
}

const std::vector<std::size_t>& ColourHistogram::plane(int a, int b) const {
  return plane_[std::size_t(planeIndex(a, b))];
}

std::size_t ColourHistogram::maxChannelCount() const {
  std::size_t m = 0;
  for (const auto& c : channel_) m = std::max(m, *std::max_element(c.begin(), c.end()));
  return m;
}

std::size_t ColourHistogram::maxPlaneCount(int a, int b) const {
  const auto& p = plane(a, b);
  return *std::max_element(p.begin(), p.end());
}

std::pair<int, int> ColourHistogram::binRange(const ColourBlock& block, int c) const {
  if (c < 0 || c > 2) throw std::invalid_argument("colour histogram: channel must be 0, 1 or 2");
  const std::uint8_t lo = c == 0 ? block.min.r : c == 1 ? block.min.g : block.min.b;
  const std::uint8_t hi = c == 0 ? block.max.r : c == 1 ? block.max.g : block.max.b;
  return {binOf(lo), binOf(hi)};
}

}  // namespace ghostlab
