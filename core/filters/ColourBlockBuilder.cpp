#include "core/filters/ColourBlockBuilder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ghostlab {

void validate(const ColourBlockParams& p) {
  if (!(p.k >= 0.0f)) throw std::invalid_argument("colour blocks: k must be >= 0");
  if (!(p.minHalfWidth >= 0.0f && p.minHalfWidth <= 255.0f))
    throw std::invalid_argument("colour blocks: min_half_width must be in [0, 255]");
}

ColourBlock fitColourBlock(const std::vector<Rgb8>& colours, const ColourBlockParams& p) {
  validate(p);
  if (colours.empty()) throw std::invalid_argument("colour blocks: no colours to fit");
  double sum[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
  for (const Rgb8& c : colours) {
    const double v[3] = {double(c.r), double(c.g), double(c.b)};
    for (int a = 0; a < 3; ++a) {
      sum[a] += v[a];
      sq[a] += v[a] * v[a];
    }
  }
  const double n = double(colours.size());
  std::uint8_t lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    const double mean = sum[a] / n;
    const double sd = std::sqrt(std::max(0.0, sq[a] / n - mean * mean));
    const double half = std::max(double(p.k) * sd, double(p.minHalfWidth));
    lo[a] = std::uint8_t(std::clamp(std::ceil(mean - half - 1e-9), 0.0, 255.0));
    hi[a] = std::uint8_t(std::clamp(std::floor(mean + half + 1e-9), 0.0, 255.0));
  }
  return ColourBlock{{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}};
}

std::vector<ColourBlock> buildColourBlocks(const std::vector<Robot>& robots, const ColourBlockParams& p) {
  validate(p);
  std::vector<ColourBlock> out;
  for (const Robot& r : robots) {
    std::vector<Rgb8> side(r.body.colours.begin(), r.body.colours.begin() + 4);
    if (std::all_of(side.begin(), side.end(), [](Rgb8 c) { return c == Rgb8{}; })) continue;
    const ColourBlock b = fitColourBlock(side, p);
    if (std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
  }
  return out;
}

}  // namespace ghostlab
