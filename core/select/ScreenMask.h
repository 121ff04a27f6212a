#pragma once
// A shape drawn on screen (rectangle, lasso polygon, brush disc), rasterised once into a
// mask of the pixels whose centre lies inside it, over the shape's bounding box clipped to
// the viewport. Looking a projected point's pixel up in the mask is the whole per-point
// test, whatever the shape. A point is inside a shape when the centre of the pixel it
// projects into is inside.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/select/Camera.h"

namespace ghostlab::select {

using ScreenPolygon = std::vector<Eigen::Vector2f>;

/// Even-odd (crossing-number) test of a point against a closed polygon, in pixels.
/// Exact for the float inputs; the rasteriser below uses the same arithmetic.
bool polygonContains(const ScreenPolygon& polygon, const Eigen::Vector2f& p);

class ScreenMask {
 public:
  ScreenMask() = default;
  /// Axis-aligned rectangle with corners a and b (any two opposite corners), edges included.
  static ScreenMask rectangle(const Eigen::Vector2f& a, const Eigen::Vector2f& b, Viewport viewport);
  /// Closed polygon (the last vertex joins the first), even-odd rule. Fewer than 3
  /// vertices give an empty mask.
  static ScreenMask polygon(const ScreenPolygon& vertices, Viewport viewport);
  /// Disc of the given radius about centre, boundary included.
  static ScreenMask disc(const Eigen::Vector2f& centre, float radius, Viewport viewport);

  bool empty() const { return width_ <= 0 || height_ <= 0; }
  int x0() const { return x0_; }
  int y0() const { return y0_; }
  int width() const { return width_; }
  int height() const { return height_; }
  /// Pixel (px, py) in viewport pixels is inside.
  bool contains(int px, int py) const {
    const int x = px - x0_, y = py - y0_;
    return x >= 0 && y >= 0 && x < width_ && y < height_ &&
           ((packed_[std::size_t(y) * wordsPerRow_ + std::size_t(x >> 6)] >> (x & 63)) & 1u);
  }
  /// The bounding box's pixels packed 64 a word (bit x & 63 of word x >> 6 of a row, x
  /// from x0()), wordsPerRow() words a row: a bit a pixel, so a whole-view mask stays in
  /// cache while points land on it in any order.
  const std::uint64_t* packed() const { return packed_.data(); }
  std::size_t wordsPerRow() const { return wordsPerRow_; }
  /// Every pixel of the bounding box is inside (a rectangle): the box test suffices.
  bool fillsBox() const { return fillsBox_; }
  /// Number of pixels inside.
  std::size_t area() const;

 private:
  void allocate(int x0, int y0, int x1, int y1);  // inclusive pixel range, may be empty
  /// Flips pixels a..b (viewport columns, inclusive) of a row of the box.
  void flipSpan(int row, int a, int b);
  int x0_ = 0, y0_ = 0, width_ = 0, height_ = 0;
  std::vector<std::uint64_t> packed_;
  std::size_t wordsPerRow_ = 0;
  bool fillsBox_ = false;
};

}  // namespace ghostlab::select
