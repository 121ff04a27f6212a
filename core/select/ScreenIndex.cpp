#include "core/select/ScreenIndex.h"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/select/Projector.h"

namespace ghostlab::select {

namespace {
constexpr std::uint32_t kOut = std::numeric_limits<std::uint32_t>::max();
}

ScreenIndex::ScreenIndex(const PointSet& points, const Camera& camera, const DepthBuffer* visible, int tile)
    : tile_(tile), points_(points.count) {
  if (tile < 1) throw std::invalid_argument("screen index: tile size " + std::to_string(tile) + " must be at least 1");
  const Viewport vp = camera.viewport();
  if (vp.width > 65535 || vp.height > 65535)
    throw std::invalid_argument("screen index: viewport larger than 65535 pixels");
  tilesX_ = (vp.width + tile - 1) / tile;
  tilesY_ = (vp.height + tile - 1) / tile;
  const float fw = float(vp.width), fh = float(vp.height);

  // Pass 1 (parallel): each point's packed pixel, or kOut.
  std::vector<std::uint32_t> pix(points.count);
  const Projector proj(camera);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.count, 1 << 14),
                    [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const float* p = points.xyz + 3 * i;
      float px, py;
      const bool front = proj.project(p, px, py);
      bool in = front & (px >= 0.0f) & (px < fw) & (py >= 0.0f) & (py < fh) & points.isShown(i);
      if (in && visible) in = visible->visible(px, py, proj.depth(p));
      pix[i] = in ? (std::uint32_t(py) << 16 | std::uint32_t(px)) : kOut;
    }
  });
  // Pass 2: counting sort by tile.
  const std::size_t tiles = std::size_t(tilesX_) * std::size_t(tilesY_);
  start_.assign(tiles + 1, 0);
  auto tileOf = [&](std::uint32_t p) {
    return std::size_t((p >> 16) / std::uint32_t(tile_)) * std::size_t(tilesX_) + (p & 0xFFFFu) / std::uint32_t(tile_);
  };
  for (std::uint32_t p : pix)
    if (p != kOut) ++start_[tileOf(p) + 1];
  for (std::size_t t = 0; t < tiles; ++t) start_[t + 1] += start_[t];
  index_.resize(start_[tiles]);
  pixel_.resize(start_[tiles]);
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < pix.size(); ++i) {
    if (pix[i] == kOut) continue;
    const std::uint32_t at = fill[tileOf(pix[i])]++;
    index_[at] = std::uint32_t(i);
    pixel_[at] = pix[i];
  }
}

std::size_t ScreenIndex::mark(const ScreenMask& shape, Selection& selection, bool select) const {
  if (selection.size() < points_)
    throw std::invalid_argument("screen index of " + std::to_string(points_) + " points marks a selection of " +
                                std::to_string(selection.size()));
  if (shape.empty()) return 0;
  const int tx0 = std::max(0, shape.x0() / tile_), ty0 = std::max(0, shape.y0() / tile_);
  const int tx1 = std::min(tilesX_ - 1, (shape.x0() + shape.width() - 1) / tile_);
  const int ty1 = std::min(tilesY_ - 1, (shape.y0() + shape.height() - 1) / tile_);
  std::size_t changed = 0;
  for (int ty = ty0; ty <= ty1; ++ty)
    for (int tx = tx0; tx <= tx1; ++tx) {
      const std::size_t t = std::size_t(ty) * std::size_t(tilesX_) + std::size_t(tx);
      for (std::uint32_t k = start_[t]; k < start_[t + 1]; ++k) {
        const std::uint32_t p = pixel_[k];
        if (!shape.contains(int(p & 0xFFFFu), int(p >> 16))) continue;
        const std::uint32_t i = index_[k];
        if (selection.contains(i) != select) {
          selection.set(i, select);
          ++changed;
        }
      }
    }
  return changed;
}

}  // namespace ghostlab::select
