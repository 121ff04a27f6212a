#pragma once
// The shown points of a view bucketed by screen tile, built once when a brush stroke
// starts (the camera stays put during a stroke), so each dab of the stroke visits only the
// points under the tiles it covers instead of projecting the whole cloud again.
// With a depth buffer the index holds only the points visible in it (visible-only brush).
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/select/Camera.h"
#include "core/select/DepthBuffer.h"
#include "core/select/PointSet.h"
#include "core/select/ScreenMask.h"
#include "core/select/Selection.h"

namespace ghostlab::select {

class ScreenIndex {
 public:
  /// Indexes the shown points projecting into the viewport (and visible in `visible`
  /// when given) in tiles of `tile` pixels (>= 1; std::invalid_argument otherwise).
  ScreenIndex(const PointSet& points, const Camera& camera, const DepthBuffer* visible = nullptr, int tile = 16);

  std::size_t indexedPoints() const { return index_.size(); }

  /// Selects (select = true) or deselects the indexed points whose pixel is inside
  /// `shape`. Returns how many changed state. Throws std::invalid_argument when the
  /// selection is smaller than the indexed cloud.
  std::size_t mark(const ScreenMask& shape, Selection& selection, bool select) const;

 private:
  int tile_, tilesX_, tilesY_;
  std::size_t points_;
  std::vector<std::uint32_t> start_;   // tilesX_ * tilesY_ + 1 offsets into index_
  std::vector<std::uint32_t> index_;   // point indices, tile by tile
  std::vector<std::uint32_t> pixel_;   // packed pixel (y << 16 | x) of each, same order
};

}  // namespace ghostlab::select
