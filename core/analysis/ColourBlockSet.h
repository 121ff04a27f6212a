#pragma once
// The colour-block (IBF) editor's model: the list of RGB ranges an analyst edits, "fit from
// selection" (mean +- k SD per channel of the selected points' colours), and the points a
// block removes. The blocks are VfaParams::colourBlocks as they are (explicit IBF).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/filters/VfaParams.h"
#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab {

class ColourBlockSet {
 public:
  ColourBlockSet() = default;
  explicit ColourBlockSet(std::vector<ColourBlock> blocks);

  const std::vector<ColourBlock>& blocks() const { return blocks_; }
  std::size_t size() const { return blocks_.size(); }
  const ColourBlock& block(std::size_t i) const { return blocks_.at(i); }

  /// Appends a block (each channel put in order); returns its index.
  std::size_t add(const ColourBlock& b);
  void remove(std::size_t i);
  /// Inserts a copy of block i right after it; returns the copy's index.
  std::size_t duplicate(std::size_t i);
  /// Bounds typed in; each channel put in order.
  void setBounds(std::size_t i, Rgb8 min, Rgb8 max);
  /// One bound (channel 0 = r, 1 = g, 2 = b; min or max side), clamped so min <= max.
  void setBound(std::size_t i, int channel, bool maxSide, int value);

  /// Fits a block to the selected points' colours and appends it; returns its index.
  std::size_t addFitted(const FusedCloud& cloud, const std::vector<std::uint32_t>& selection, float k,
                        float minHalfWidth = 0.0f);
  /// Replaces block i by a fit to the selection (k changed, selection changed).
  void refit(std::size_t i, const FusedCloud& cloud, const std::vector<std::uint32_t>& selection, float k,
             float minHalfWidth = 0.0f);

 private:
  void check(std::size_t i) const;
  std::vector<ColourBlock> blocks_;
};

/// Mean +- max(k SD, minHalfWidth) per channel of the colours of `selection` (population
/// SD; bounds rounded inwards to integers, clamped to 0..255). Throws std::invalid_argument
/// for an empty selection, an index out of range or k < 0.
ColourBlock fitFromSelection(const FusedCloud& cloud, const std::vector<std::uint32_t>& selection, float k,
                             float minHalfWidth = 0.0f);

/// The block's centre colour (its swatch).
Rgb8 swatchOf(const ColourBlock& b);

/// 1 for every point whose colour lies in the block.
Mask pointsInBlock(const FusedCloud& cloud, const ColourBlock& block);

/// The points block i removes from the VFA's result: in some spotlight, colour in block i
/// (whether or not another block also holds it). `onlyThisBlock` counts those no other block
/// holds, i.e. the points deleting block i would bring back.
struct BlockEffect {
  Mask removed;
  std::size_t count = 0;
  std::size_t onlyThisBlock = 0;
};
BlockEffect blockEffect(const FusedCloud& cloud, const std::vector<Eigen::AlignedBox3f>& spotlights,
                        const std::vector<ColourBlock>& blocks, std::size_t i);

}  // namespace ghostlab
