#include "core/select/ScreenSelection.h"

#include <tbb/blocked_range.h>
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

}  // namespace

Selection selectOnScreen(const PointSet& points, const Camera& camera, const ScreenMask& shape,
                         DepthTest test, const VisibilityOptions& options) {
  if (test == DepthTest::Through || shape.empty())
    return selectOnScreen(points, camera, shape, nullptr);
  const DepthBuffer depth(points, camera, {shape.x0(), shape.y0(), shape.width(), shape.height()}, options);
  return selectOnScreen(points, camera, shape, &depth);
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
