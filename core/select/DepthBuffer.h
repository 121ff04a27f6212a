#pragma once
// A software depth buffer for "visible points only": the nearest depth of the shown points
// in each screen cell, over a region of the view. Points are drawn as squares of a few
// pixels, so a cell is splatPixels x splatPixels pixels (cells align to the pixel grid
// from the view's top-left corner, whatever the region). A point is visible when it is
// within a tolerance of the nearest depth in its cell.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/select/Camera.h"
#include "core/select/PointSet.h"

namespace ghostlab::select {

struct VisibilityOptions {
  int splatPixels = 3;              // cell size: the drawn point size (pixels)
  float depthTolerance = 0.05f;     // m behind the nearest point that still counts as visible
  float relativeTolerance = 0.02f;  // plus this fraction of the nearest depth
};

/// A pixel region [x0, x0 + width) x [y0, y0 + height) of the view.
struct PixelRegion {
  int x0 = 0, y0 = 0, width = 0, height = 0;
  static PixelRegion whole(Viewport v) { return {0, 0, v.width, v.height}; }
};

class DepthBuffer {
 public:
  /// Builds the buffer from every shown point of `points` that projects into `region`
  /// (clipped to the viewport). TBB-parallel. Throws std::invalid_argument for a
  /// splatPixels < 1 or a negative tolerance.
  DepthBuffer(const PointSet& points, const Camera& camera, PixelRegion region,
              VisibilityOptions options = {});
  /// A buffer over the region with no point in it yet, for callers that fill it with
  /// insert() while they do other work in the same pass over the points.
  static DepthBuffer empty(const Camera& camera, PixelRegion region, VisibilityOptions options = {});

  /// Lowers the cell's nearest depth to `depth` (thread-safe: atomic minimum). A position
  /// outside the region is ignored.
  void insert(float px, float py, float depth);

  /// Nearest depth in the cell of pixel position (px, py); +infinity when no point
  /// landed there or the position lies outside the region.
  float nearest(float px, float py) const;
  /// A point projected at (px, py) with eye depth `depth` is visible.
  bool visible(float px, float py, float depth) const;

  const VisibilityOptions& options() const { return options_; }

  /// Depth below which a point in a cell of nearest depth z counts as visible.
  float limit(float z) const { return z + options_.depthTolerance + options_.relativeTolerance * z; }
  /// Region test and cell lookup for the selectors' inner loops.
  bool inRegion(float px, float py) const { return (px >= x0_) & (px < x1_) & (py >= y0_) & (py < y1_); }
  /// Cell of a position inside the region (clamped: px / cell may round into the
  /// neighbouring cell at the region's edges).
  std::size_t cellIndex(float px, float py) const {
    const int cx = std::clamp(int(px * invCell_) - cellX0_, 0, cellsX_ - 1);
    const int cy = std::clamp(int(py * invCell_) - cellY0_, 0, cellsY_ - 1);
    return std::size_t(cy) * std::size_t(cellsX_) + std::size_t(cx);
  }
  float cellDepth(std::size_t cell) const { return depth_[cell]; }
  /// insert() for a position known to be in the region.
  void insertInRegion(float px, float py, float depth);

 private:
  DepthBuffer(const Camera& camera, PixelRegion region, VisibilityOptions options);
  VisibilityOptions options_;
  float invCell_ = 1;
  int cellX0_ = 0, cellY0_ = 0, cellsX_ = 0, cellsY_ = 0;
  float x0_ = 0, y0_ = 0, x1_ = 0, y1_ = 0;  // pixel region, x1/y1 exclusive (empty by default)
  std::vector<float> depth_;  // cellsX_ * cellsY_, +inf where empty
};

}  // namespace ghostlab::select
