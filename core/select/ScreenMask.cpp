#include "core/select/ScreenMask.h"

#include <algorithm>
#include <cmath>
#include <bit>

namespace ghostlab::select {

namespace {

/// x where edge a-b crosses the horizontal line y (PNPOLY's expression).
inline float crossingX(const Eigen::Vector2f& a, const Eigen::Vector2f& b, float y) {
  return (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x();
}

/// First pixel column i whose centre i + 0.5 satisfies centre >= x.
int firstCentreAtOrAfter(float x) {
  int i = int(std::ceil(x - 0.5f));
  while (float(i) + 0.5f < x) ++i;
  while (float(i - 1) + 0.5f >= x) --i;
  return i;
}

/// Last pixel column i whose centre satisfies centre <= x.
int lastCentreAtOrBefore(float x) {
  int i = int(std::floor(x - 0.5f));
  while (float(i + 1) + 0.5f <= x) ++i;
  while (float(i) + 0.5f > x) --i;
  return i;
}

/// Last pixel column i whose centre satisfies centre < x.
int lastCentreBefore(float x) {
  int i = lastCentreAtOrBefore(x);
  while (float(i) + 0.5f >= x) --i;
  return i;
}

/// Clamps a float to a safe int range before conversion.
float clampCoord(float v) { return std::clamp(v, -1.0e7f, 1.0e7f); }

}  // namespace

bool polygonContains(const ScreenPolygon& poly, const Eigen::Vector2f& p) {
  bool inside = false;
  const std::size_t n = poly.size();
  if (n < 3) return false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2f& a = poly[j];
    const Eigen::Vector2f& b = poly[i];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < crossingX(a, b, p.y())) inside = !inside;
  }
  return inside;
}

void ScreenMask::allocate(int x0, int y0, int x1, int y1) {
  x0_ = x0;
  y0_ = y0;
  width_ = std::max(0, x1 - x0 + 1);
  height_ = std::max(0, y1 - y0 + 1);
  if (width_ == 0 || height_ == 0) width_ = height_ = 0;
  wordsPerRow_ = (std::size_t(width_) + 63) / 64;
  packed_.assign(wordsPerRow_ * std::size_t(height_), 0);
  fillsBox_ = false;
}

void ScreenMask::flipSpan(int row, int a, int b) {
  a = std::max(a, x0_) - x0_;
  b = std::min(b, x0_ + width_ - 1) - x0_;
  if (a > b) return;
  std::uint64_t* w = packed_.data() + std::size_t(row) * wordsPerRow_;
  const int wa = a >> 6, wb = b >> 6;
  const std::uint64_t lo = ~std::uint64_t(0) << (a & 63);
  const std::uint64_t hi = ~std::uint64_t(0) >> (63 - (b & 63));
  if (wa == wb) {
    w[wa] ^= lo & hi;
    return;
  }
  w[wa] ^= lo;
  for (int k = wa + 1; k < wb; ++k) w[k] = ~w[k];
  w[wb] ^= hi;
}

std::size_t ScreenMask::area() const {
  std::size_t n = 0;
  for (std::uint64_t w : packed_) n += std::size_t(std::popcount(w));
  return n;
}

ScreenMask ScreenMask::rectangle(const Eigen::Vector2f& a, const Eigen::Vector2f& b, Viewport vp) {
  ScreenMask m;
  const float minX = clampCoord(std::min(a.x(), b.x())), maxX = clampCoord(std::max(a.x(), b.x()));
  const float minY = clampCoord(std::min(a.y(), b.y())), maxY = clampCoord(std::max(a.y(), b.y()));
  const int ix0 = std::max(0, firstCentreAtOrAfter(minX));
  const int iy0 = std::max(0, firstCentreAtOrAfter(minY));
  const int ix1 = std::min(vp.width - 1, lastCentreAtOrBefore(maxX));
  const int iy1 = std::min(vp.height - 1, lastCentreAtOrBefore(maxY));
  m.allocate(ix0, iy0, ix1, iy1);
  for (int row = 0; row < m.height_; ++row) m.flipSpan(row, ix0, ix1);
  m.fillsBox_ = !m.empty();
  return m;
}

ScreenMask ScreenMask::polygon(const ScreenPolygon& v, Viewport vp) {
  ScreenMask m;
  if (v.size() < 3) return m;
  float minX = v[0].x(), maxX = v[0].x(), minY = v[0].y(), maxY = v[0].y();
  for (const auto& p : v) {
    minX = std::min(minX, p.x());
    maxX = std::max(maxX, p.x());
    minY = std::min(minY, p.y());
    maxY = std::max(maxY, p.y());
  }
  const int ix0 = std::max(0, firstCentreAtOrAfter(clampCoord(minX)));
  const int iy0 = std::max(0, firstCentreAtOrAfter(clampCoord(minY)));
  const int ix1 = std::min(vp.width - 1, lastCentreAtOrBefore(clampCoord(maxX)));
  const int iy1 = std::min(vp.height - 1, lastCentreAtOrBefore(clampCoord(maxY)));
  m.allocate(ix0, iy0, ix1, iy1);
  if (m.empty()) return m;

  std::vector<float> xs;
  const std::size_t n = v.size();
  for (int row = 0; row < m.height_; ++row) {
    const float yc = float(m.y0_ + row) + 0.5f;
    xs.clear();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
      const Eigen::Vector2f& a = v[j];
      const Eigen::Vector2f& b = v[i];
      if ((a.y() > yc) != (b.y() > yc)) xs.push_back(crossingX(a, b, yc));
    }
    std::sort(xs.begin(), xs.end());
    // A centre xc is inside when an odd number of crossings lie strictly right of it,
    // that is xc in [xs[2k], xs[2k+1]).
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2)  // (the spans are disjoint)
      m.flipSpan(row, firstCentreAtOrAfter(clampCoord(xs[k])), lastCentreBefore(clampCoord(xs[k + 1])));
  }
  return m;
}

ScreenMask ScreenMask::disc(const Eigen::Vector2f& c, float r, Viewport vp) {
  ScreenMask m;
  if (!(r >= 0)) return m;
  const float cx = clampCoord(c.x()), cy = clampCoord(c.y());
  const int ix0 = std::max(0, firstCentreAtOrAfter(cx - r));
  const int iy0 = std::max(0, firstCentreAtOrAfter(cy - r));
  const int ix1 = std::min(vp.width - 1, lastCentreAtOrBefore(cx + r));
  const int iy1 = std::min(vp.height - 1, lastCentreAtOrBefore(cy + r));
  m.allocate(ix0, iy0, ix1, iy1);
  const float r2 = r * r;
  for (int row = 0; row < m.height_; ++row) {
    const float dy = float(m.y0_ + row) + 0.5f - cy;
    if (dy * dy > r2) continue;
    // The row's span from the circle, then settled on the exact test at both ends.
    const float half = std::sqrt(std::max(0.0f, r2 - dy * dy));
    auto inside = [&](int x) {
      const float dx = float(x) + 0.5f - cx;
      return dx * dx + dy * dy <= r2;
    };
    int a = firstCentreAtOrAfter(cx - half), b = lastCentreAtOrBefore(cx + half);
    while (a <= b && !inside(a)) ++a;
    while (inside(a - 1)) --a;
    while (b >= a && !inside(b)) --b;
    while (inside(b + 1)) ++b;
    if (a <= b) m.flipSpan(row, a, b);
  }
  return m;
}

}  // namespace ghostlab::select
