#include "core/select/ScreenSelection.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include "core/select/Projector.h"

namespace ghostlab::select {

namespace {

/// The per-point loop, specialised so a rectangle skips the mask lookup and a
/// through-the-cloud selection skips the depth test. Writes a 0/1 byte per point and
/// returns how many are 1.
template <bool kFillsBox, bool kDepth>
std::size_t selectRange(const PointSet& points, const Projector& proj, const ScreenMask& shape,
                        const DepthBuffer* depth, std::uint8_t* out, std::size_t begin, std::size_t end) {
  const float fx0 = float(shape.x0()), fy0 = float(shape.y0());
  const float fw = float(shape.width()), fh = float(shape.height());
  const std::size_t wpr = shape.wordsPerRow();
  const std::uint64_t* mask = shape.packed();
  std::size_t n = 0;
  for (std::size_t i = begin; i < end; ++i) {
    const float* p = points.xyz + 3 * i;
    float px, py;
    const bool front = proj.project(p, px, py);
    const float lx = px - fx0, ly = py - fy0;
    const bool in = front & (lx >= 0.0f) & (lx < fw) & (ly >= 0.0f) & (ly < fh);
    bool hit = in & points.isShown(i);
    if constexpr (!kFillsBox) {
      // Pixel (0, 0) when outside, so the lookup never leaves the mask: no branch needed.
      const unsigned x = in ? unsigned(lx) : 0u, y = in ? unsigned(ly) : 0u;
      hit &= ((mask[std::size_t(y) * wpr + (x >> 6)] >> (x & 63u)) & 1u) != 0;
    }
    if constexpr (kDepth) {
      if (hit) hit = depth->inRegion(px, py) &&
                     proj.depth(p) <= depth->limit(depth->cellDepth(depth->cellIndex(px, py)));
    }
    out[i] = std::uint8_t(hit);
    n += hit;
  }
  return n;
}

/// The first pass of a visible-only selection: every shown point in the shape's box lowers
/// its cell's depth (occluders just outside the shape count too), and the points in the
/// shape are marked 1.
template <bool kFillsBox>
void markAndFillDepth(const PointSet& points, const Projector& proj, const ScreenMask& shape, DepthBuffer& depth,
                      std::uint8_t* out, std::size_t begin, std::size_t end) {
  const float fx0 = float(shape.x0()), fy0 = float(shape.y0());
  const float fw = float(shape.width()), fh = float(shape.height());
  const std::size_t wpr = shape.wordsPerRow();
  const std::uint64_t* mask = shape.packed();
  for (std::size_t i = begin; i < end; ++i) {
    const float* p = points.xyz + 3 * i;
    float px, py;
    const bool front = proj.project(p, px, py);
    const float lx = px - fx0, ly = py - fy0;
    const bool in = front & (lx >= 0.0f) & (lx < fw) & (ly >= 0.0f) & (ly < fh) & points.isShown(i);
    if (!in) continue;
    depth.insert(px, py, proj.depth(p));
    if constexpr (kFillsBox) {
      out[i] = 1;
    } else {
      const unsigned x = unsigned(lx), y = unsigned(ly);
      out[i] = std::uint8_t((mask[std::size_t(y) * wpr + (x >> 6)] >> (x & 63u)) & 1u);
    }
  }
}

}  // namespace

Selection selectOnScreen(const PointSet& points, const Camera& camera, const ScreenMask& shape,
                         DepthTest test, const VisibilityOptions& options) {
  if (test == DepthTest::Through || shape.empty() || points.count == 0)
    return selectOnScreen(points, camera, shape, nullptr);
  // Two passes. The first projects every point once: it fills the depth buffer over the
  // shape's box and marks the points in the shape. The second re-projects only those
  // candidates and keeps the ones within tolerance of their cell's nearest depth.
  DepthBuffer depth = DepthBuffer::empty(camera, {shape.x0(), shape.y0(), shape.width(), shape.height()}, options);
  std::vector<std::uint8_t> bits(points.count, 0);
  std::uint8_t* out = bits.data();
  const Projector proj(camera);
  auto kernel = shape.fillsBox() ? &markAndFillDepth<true> : &markAndFillDepth<false>;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.count, 1 << 14),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      kernel(points, proj, shape, depth, out, r.begin(), r.end());
                    });
  const std::size_t count = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, points.count, 1 << 14), std::size_t(0),
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t acc) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          if (!out[i]) continue;
          const float* p = points.xyz + 3 * i;
          float px, py;
          proj.project(p, px, py);
          const bool visible = proj.depth(p) <= depth.limit(depth.cellDepth(depth.cellIndex(px, py)));
          out[i] = std::uint8_t(visible);
          acc += visible;
        }
        return acc;
      },
      [](std::size_t a, std::size_t b) { return a + b; });
  return Selection::fromCountedBits(std::move(bits), count);
}

Selection selectOnScreen(const PointSet& points, const Camera& camera, const ScreenMask& shape,
                         const DepthBuffer* depth) {
  std::vector<std::uint8_t> bits(points.count, 0);
  if (shape.empty() || points.count == 0) return Selection::fromCountedBits(std::move(bits), 0);

  const Projector proj(camera);
  auto kernel = shape.fillsBox() ? (depth ? &selectRange<true, true> : &selectRange<true, false>)
                                 : (depth ? &selectRange<false, true> : &selectRange<false, false>);
  std::uint8_t* out = bits.data();
  const std::size_t count = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, points.count, 1 << 14), std::size_t(0),
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t acc) {
        return acc + kernel(points, proj, shape, depth, out, r.begin(), r.end());
      },
      [](std::size_t a, std::size_t b) { return a + b; });
  return Selection::fromCountedBits(std::move(bits), count);
}

}  // namespace ghostlab::select
