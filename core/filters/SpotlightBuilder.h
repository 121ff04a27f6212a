#pragma once
// Automatic spotlight (SPF) construction, paper Sec. 4.2: around each robot take n horizontal
// slices (wedges of the given angle and thickness w at sensor height, spaced equally in
// azimuth) and n vertical slices (slabs of thickness w through the robot, each split into a
// downward and an upward wedge of the given angle about the vertical). In each slice the d %
// most distant points bound one box. GhostLab's reading of "bound a region" (the paper gives
// no more): the box's thin axis (x or y for a horizontal slice, whichever the distant points
// spread least along; z for a vertical one) spans the 5th to 95th percentile of those points
// plus padding, and its other two axes span the whole cloud, so one slice's box covers its
// whole wall, floor or ceiling. Boxes on the same axis whose thin ranges overlap are merged.
// Slices are taken at several positions of each robot (evenly spaced frames).
#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "core/filters/VfaParams.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab {

/// One slice of the construction, recorded for the GUI's step-by-step view.
struct SpotlightSlice {
  enum class Kind { Horizontal, Down, Up };
  Kind kind = Kind::Horizontal;
  int robot = 0;
  std::size_t frame = 0;                 // the frame whose sensor pose the slice is taken at
  int index = 0;                         // slice i of n
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();  // that sensor position
  std::vector<std::uint32_t> points;     // cloud indices of the slice's (sampled) points
  std::vector<std::uint32_t> distant;    // the d % most distant of them, which bound the box
  bool hasBox = false;                   // too few points give no box
  Eigen::AlignedBox3f box;               // the slice's box before merging
};

/// Every slice in construction order, and the merged boxes buildSpotlights returns.
struct SpotlightTrace {
  std::vector<SpotlightSlice> slices;
  std::vector<Eigen::AlignedBox3f> boxes;
};

/// `trace`, when given, records each slice (filled only when asked: it costs memory).
std::vector<Eigen::AlignedBox3f> buildSpotlights(const Session& session, const SpotlightParams& params,
                                                 const Mask* active = nullptr, SpotlightTrace* trace = nullptr);

/// Throws std::invalid_argument naming the field when a parameter is out of range.
void validate(const SpotlightParams& params);

}  // namespace ghostlab
