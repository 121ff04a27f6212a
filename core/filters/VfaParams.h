#pragma once
// Parameters of the visual-focus-of-attention filter (seed 1, eqs. 8-10): the spotlight set
// SPF (axis-aligned boxes) and the inattentional-blindness set IBF (RGB blocks), each given
// explicitly or built automatically (SpotlightBuilder, ColourBlockBuilder). The GUI's
// spotlight and colour-block editors edit these same structs.
#include <Eigen/Geometry>
#include <vector>

#include "core/model/Robot.h"

namespace ghostlab {

/// An RGB range, inclusive on both ends.
struct ColourBlock {
  Rgb8 min, max;
  bool contains(Rgb8 c) const {
    return c.r >= min.r && c.r <= max.r && c.g >= min.g && c.g <= max.g && c.b >= min.b && c.b <= max.b;
  }
  bool operator==(const ColourBlock&) const = default;
};

/// Automatic SPF construction (paper Sec. 4.2): slices around each robot, the most distant
/// points of each bound one box.
struct SpotlightParams {
  int slices = 4;              // n horizontal and n vertical slices
  float sliceAngleDeg = 30.0f; // angular width of a slice
  float thickness = 0.2f;      // w (m)
  float distantFraction = 0.2f;// d: share of a slice's points, the most distant, that bound a box
  float padding = 0.05f;       // boxes grown by this much (m) on their thin axis
  int posesPerRobot = 8;       // robot positions (evenly spaced frames) the slices are taken at
  int maxSamples = 200000;     // cloud points sampled (evenly) for the construction
};

/// Automatic IBF construction: a normal distribution fitted to the colours of a robot's
/// side view (its body's side colours); the block is mean +- k SD per channel.
struct ColourBlockParams {
  float k = 1.0f;
  float minHalfWidth = 12.0f;  // a block is at least mean +- this per channel (flat colours)
};

struct VfaParams {
  bool autoSpotlights = true;                  // build SPF from the session at run time
  std::vector<Eigen::AlignedBox3f> spotlights; // used when autoSpotlights is false
  SpotlightParams spotlight;
  bool autoColourBlocks = true;                // build IBF from the robots' colours at run time
  std::vector<ColourBlock> colourBlocks;       // used when autoColourBlocks is false
  ColourBlockParams colour;
};

}  // namespace ghostlab
