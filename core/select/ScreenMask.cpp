#include "core/select/ScreenMask.h"

#include <algorithm>
#include <cmath>
#include <numeric>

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
  bits_.clear();
  x0_ = x0;
  y0_ = y0;
  width_ = std::max(0, x1 - x0 + 1);
  height_ = std::max(0, y1 - y0 + 1);
  if (width_ == 0 || height_ == 0) width_ = height_ = 0;
  bits_.assign(std::size_t(width_) * std::size_t(height_), 0);
}

void ScreenMask::pack() {
  wordsPerRow_ = (std::size_t(width_) + 63) / 64;
  packed_.assign(wordsPerRow_ * std::size_t(height_), 0);
  bool full = !empty();
  for (int y = 0; y < height_; ++y) {
    const std::uint8_t* row = bits_.data() + std::size_t(y) * std::size_t(width_);
    std::uint64_t* out = packed_.data() + std::size_t(y) * wordsPerRow_;
    for (int x = 0; x < width_; ++x) {
      out[x >> 6] |= std::uint64_t(row[x] != 0) << (x & 63);
      full = full && row[x];
    }
  }
  fillsBox_ = full;
}

std::size_t ScreenMask::area() const {
  return std::size_t(std::count(bits_.begin(), bits_.end(), std::uint8_t(1)));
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
  std::fill(m.bits_.begin(), m.bits_.end(), std::uint8_t(1));
  m.pack();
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
  if (m.empty()) return m;  // (an empty mask needs no packing)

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
    std::uint8_t* out = m.bits_.data() + std::size_t(row) * std::size_t(m.width_);
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      const int a = std::max(m.x0_, firstCentreAtOrAfter(clampCoord(xs[k])));
      const int b = std::min(m.x0_ + m.width_ - 1, lastCentreBefore(clampCoord(xs[k + 1])));
      for (int x = a; x <= b; ++x) out[x - m.x0_] ^= 1;  // xor keeps even-odd under ties
    }
  }
  m.pack();
  return m;
}

ScreenMask ScreenMask::disc(const Eigen::Vector2f& c, float r, Viewport vp) {
  ScreenMask m;
  if (!(r >= 0)) return m;  // (an empty mask needs no packing)
  const float cx = clampCoord(c.x()), cy = clampCoord(c.y());
  const int ix0 = std::max(0, firstCentreAtOrAfter(cx - r));
  const int iy0 = std::max(0, firstCentreAtOrAfter(cy - r));
  const int ix1 = std::min(vp.width - 1, lastCentreAtOrBefore(cx + r));
  const int iy1 = std::min(vp.height - 1, lastCentreAtOrBefore(cy + r));
  m.allocate(ix0, iy0, ix1, iy1);
  const float r2 = r * r;
  for (int row = 0; row < m.height_; ++row) {
    const float dy = float(m.y0_ + row) + 0.5f - cy;
    std::uint8_t* out = m.bits_.data() + std::size_t(row) * std::size_t(m.width_);
    for (int col = 0; col < m.width_; ++col) {
      const float dx = float(m.x0_ + col) + 0.5f - cx;
      out[col] = dx * dx + dy * dy <= r2 ? 1 : 0;
    }
  }
  m.pack();
  return m;
}

}  // namespace ghostlab::select
