#include "core/select/ScreenSelection.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/select/Projector.h"

namespace ghostlab::select {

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
  if (shape.empty() || points.count == 0) return Selection::fromBits(std::move(bits));

  const Projector proj(camera);
  const float fx0 = float(shape.x0()), fy0 = float(shape.y0());
  const float fw = float(shape.width()), fh = float(shape.height());
  const std::size_t w = std::size_t(shape.width());
  const std::uint8_t* mask = shape.data();
  std::uint8_t* out = bits.data();

  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.count, 1 << 14),
                    [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const float* p = points.xyz + 3 * i;
      float px, py;
      const bool front = proj.project(p, px, py);
      const float lx = px - fx0, ly = py - fy0;
      const bool in = front & (lx >= 0.0f) & (lx < fw) & (ly >= 0.0f) & (ly < fh);
      // Index 0 when outside, so the lookup below never leaves the mask: no branch needed.
      const std::size_t idx = in ? std::size_t(int(ly)) * w + std::size_t(int(lx)) : 0;
      std::uint8_t hit = std::uint8_t(in & (mask[idx] != 0) & points.isShown(i));
      if (depth && hit) {
        hit = std::uint8_t(depth->inRegion(px, py) &&
                           proj.depth(p) <= depth->limit(depth->cellDepth(depth->cellIndex(px, py))));
      }
      out[i] = hit;
    }
  });
  return Selection::fromBits(std::move(bits));
}

}  // namespace ghostlab::select
