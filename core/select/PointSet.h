#pragma once
// The points a selection is made over: interleaved xyz (3 floats a point, world frame) and
// optionally which of them are shown. Hidden points are never selected and never hide
// other points from a visible-only selection.
#include <cstddef>
#include <cstdint>

#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab::select {

struct PointSet {
  const float* xyz = nullptr;
  std::size_t count = 0;
  const std::uint8_t* shown = nullptr;  // a byte per point, non-zero = shown; null = all

  bool isShown(std::size_t i) const { return !shown || shown[i]; }

  /// The fused cloud, with `shown` (a Mask of cloud.size(), 1 = shown) when given.
  /// Throws std::invalid_argument when the mask size differs from the cloud's.
  static PointSet of(const FusedCloud& cloud, const Mask* shown = nullptr);
};

}  // namespace ghostlab::select
