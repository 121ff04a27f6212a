#pragma once
// The cloud's colour distribution for the colour-block editor: one histogram per channel and
// the three 2-D channel planes (r-g, r-b, g-b), with `bins` equal bins over 0..255 (bin of a
// value v = v * bins / 256). A colour block is drawn over a plane as the bin rectangle
// binRange() gives for each of its two channels.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/filters/VfaParams.h"
#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab {

class ColourHistogram {
 public:
  /// bins in 1..256; only the points with only[i] != 0 when `only` is given.
  ColourHistogram(const FusedCloud& cloud, int bins, const Mask* only = nullptr);

  int bins() const { return bins_; }
  std::size_t points() const { return points_; }
  int binOf(std::uint8_t v) const { return int(v) * bins_ / 256; }
  /// Points per bin of channel c (0 = r, 1 = g, 2 = b).
  const std::vector<std::size_t>& channel(int c) const { return channel_.at(std::size_t(c)); }
  /// Points per cell of the plane of channels (a, b), a < b, row-major: cell(ia, ib) at
  /// ia * bins + ib.
  const std::vector<std::size_t>& plane(int a, int b) const;
  std::size_t cell(int a, int b, int ia, int ib) const { return plane(a, b)[std::size_t(ia * bins_ + ib)]; }
  std::size_t maxChannelCount() const;
  std::size_t maxPlaneCount(int a, int b) const;
  /// First and last bin the block covers on channel c.
  std::pair<int, int> binRange(const ColourBlock& block, int c) const;

 private:
  static int planeIndex(int a, int b);
  int bins_;
  std::size_t points_ = 0;
  std::vector<std::vector<std::size_t>> channel_;  // 3
  std::vector<std::vector<std::size_t>> plane_;    // rg, rb, gb
};

}  // namespace ghostlab
