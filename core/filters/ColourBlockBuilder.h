#pragma once
// Automatic colour-block (IBF) construction, paper Sec. 4.2: one block per robot, from a
// normal distribution fitted to the colours of its side view. Without images of the robot,
// the side view's colours are its body model's side colours (front, back, left, right);
// the block spans mean +- max(k SD, minHalfWidth) per channel. Robots whose colours are all
// unset (black: imported data) give no block. Identical blocks are listed once.
#include <vector>

#include "core/filters/VfaParams.h"
#include "core/model/Robot.h"

namespace ghostlab {

std::vector<ColourBlock> buildColourBlocks(const std::vector<Robot>& robots, const ColourBlockParams& params);

/// Mean +- max(k SD, minHalfWidth) of a set of colours (the GUI's "fit from selection").
ColourBlock fitColourBlock(const std::vector<Rgb8>& colours, const ColourBlockParams& params);

void validate(const ColourBlockParams& params);

}  // namespace ghostlab
