#include "core/analysis/ColourBlockSet.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/filters/ColourBlockBuilder.h"

namespace ghostlab {

namespace {
ColourBlock ordered(Rgb8 a, Rgb8 b) {
  return ColourBlock{{std::min(a.r, b.r), std::min(a.g, b.g), std::min(a.b, b.b)},
                     {std::max(a.r, b.r), std::max(a.g, b.g), std::max(a.b, b.b)}};
}
std::uint8_t& channel(Rgb8& c, int ch) { return ch == 0 ? c.r : ch == 1 ? c.g : c.b; }
Rgb8 colourAt(const FusedCloud& cloud, std::size_t i) {
  return {cloud.rgb[3 * i], cloud.rgb[3 * i + 1], cloud.rgb[3 * i + 2]};
}
}  // namespace

ColourBlockSet::ColourBlockSet(std::vector<ColourBlock> blocks) {
  for (const auto& b : blocks) add(b);
}

void ColourBlockSet::check(std::size_t i) const {
  if (i >= blocks_.size())
    throw std::out_of_range("colour blocks: no block " + std::to_string(i) + " (there are " +
                            std::to_string(blocks_.size()) + ")");
}

std::size_t ColourBlockSet::add(const ColourBlock& b) {
  blocks_.push_back(ordered(b.min, b.max));
  return blocks_.size() - 1;
}

void ColourBlockSet::remove(std::size_t i) {
  check(i);
  blocks_.erase(blocks_.begin() + std::ptrdiff_t(i));
}

std::size_t ColourBlockSet::duplicate(std::size_t i) {
  check(i);
  const ColourBlock copy = blocks_[i];
  blocks_.insert(blocks_.begin() + std::ptrdiff_t(i) + 1, copy);
  return i + 1;
}

void ColourBlockSet::setBounds(std::size_t i, Rgb8 min, Rgb8 max) {
  check(i);
  blocks_[i] = ordered(min, max);
}

void ColourBlockSet::setBound(std::size_t i, int ch, bool maxSide, int value) {
  check(i);
  if (ch < 0 || ch > 2) throw std::invalid_argument("colour blocks: channel must be 0, 1 or 2");
  ColourBlock& b = blocks_[i];
  const int v = std::clamp(value, 0, 255);
  if (maxSide)
    channel(b.max, ch) = std::uint8_t(std::max<int>(v, channel(b.min, ch)));
  else
    channel(b.min, ch) = std::uint8_t(std::min<int>(v, channel(b.max, ch)));
}

std::size_t ColourBlockSet::addFitted(const FusedCloud& cloud, const std::vector<std::uint32_t>& selection, float k,
                                      float minHalfWidth) {
  return add(fitFromSelection(cloud, selection, k, minHalfWidth));
}

void ColourBlockSet::refit(std::size_t i, const FusedCloud& cloud, const std::vector<std::uint32_t>& selection,
                           float k, float minHalfWidth) {
  check(i);
  blocks_[i] = fitFromSelection(cloud, selection, k, minHalfWidth);
}

ColourBlock fitFromSelection(const FusedCloud& cloud, const std::vector<std::uint32_t>& selection, float k,
                             float minHalfWidth) {
  if (selection.empty()) throw std::invalid_argument("colour blocks: fit from selection needs selected points");
  std::vector<Rgb8> colours;
  colours.reserve(selection.size());
  for (std::uint32_t i : selection) {
    if (i >= cloud.size())
      throw std::invalid_argument("colour blocks: selected point " + std::to_string(i) + " is not in the cloud (" +
                                  std::to_string(cloud.size()) + " points)");
    colours.push_back(colourAt(cloud, i));
  }
  return fitColourBlock(colours, ColourBlockParams{k, minHalfWidth});
}

Rgb8 swatchOf(const ColourBlock& b) {
  auto mid = [](std::uint8_t lo, std::uint8_t hi) { return std::uint8_t((int(lo) + int(hi) + 1) / 2); };
  return {mid(b.min.r, b.max.r), mid(b.min.g, b.max.g), mid(b.min.b, b.max.b)};
}

Mask pointsInBlock(const FusedCloud& cloud, const ColourBlock& block) {
  Mask m(cloud.size(), 0);
  for (std::size_t i = 0; i < cloud.size(); ++i) m[i] = block.contains(colourAt(cloud, i)) ? 1 : 0;
  return m;
}

BlockEffect blockEffect(const FusedCloud& cloud, const std::vector<Eigen::AlignedBox3f>& spotlights,
                        const std::vector<ColourBlock>& blocks, std::size_t i) {
  if (i >= blocks.size()) throw std::out_of_range("colour blocks: no block " + std::to_string(i));
  BlockEffect e;
  e.removed.assign(cloud.size(), 0);
  for (std::size_t p = 0; p < cloud.size(); ++p) {
    const Rgb8 c = colourAt(cloud, p);
    if (!blocks[i].contains(c)) continue;
    const Eigen::Vector3f x = cloud.point(p);
    bool lit = false;
    for (const auto& s : spotlights) lit |= !s.isEmpty() && s.contains(x);
    if (!lit) continue;
    e.removed[p] = 1;
    ++e.count;
    bool other = false;
    for (std::size_t k = 0; k < blocks.size() && !other; ++k) other = k != i && blocks[k].contains(c);
    if (!other) ++e.onlyThisBlock;
  }
  return e;
}

}  // namespace ghostlab
