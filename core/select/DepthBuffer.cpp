#include "core/select/DepthBuffer.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/select/Projector.h"

namespace ghostlab::select {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
}

DepthBuffer::DepthBuffer(const Camera& camera, PixelRegion region, VisibilityOptions options)
    : options_(options) {
  if (options.splatPixels < 1)
    throw std::invalid_argument("visibility: splatPixels " + std::to_string(options.splatPixels) +
                                " must be at least 1");
  if (!(options.depthTolerance >= 0) || !(options.relativeTolerance >= 0))
    throw std::invalid_argument("visibility: depth tolerances must not be negative");
  const Viewport vp = camera.viewport();
  const int x0 = std::max(0, region.x0), y0 = std::max(0, region.y0);
  const int x1 = std::min(vp.width, region.x0 + region.width);   // exclusive
  const int y1 = std::min(vp.height, region.y0 + region.height);
  const int s = options.splatPixels;
  invCell_ = 1.0f / float(s);
  if (x1 <= x0 || y1 <= y0) return;
  x0_ = float(x0);
  y0_ = float(y0);
  x1_ = float(x1);
  y1_ = float(y1);
  cellX0_ = x0 / s;
  cellY0_ = y0 / s;
  cellsX_ = (x1 - 1) / s - cellX0_ + 1;
  cellsY_ = (y1 - 1) / s - cellY0_ + 1;
  depth_.assign(std::size_t(cellsX_) * std::size_t(cellsY_), kInf);
}

DepthBuffer DepthBuffer::empty(const Camera& camera, PixelRegion region, VisibilityOptions options) {
  return DepthBuffer(camera, region, options);
}

void DepthBuffer::insertInRegion(float px, float py, float z) {
  // Cells are filled by atomic minimum on the float's bits: depths are positive (in front
  // of the near plane), and positive IEEE floats order like their bit patterns.
  static_assert(sizeof(float) == sizeof(std::uint32_t));
  auto* cells = reinterpret_cast<std::uint32_t*>(depth_.data());
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(z);
  std::atomic_ref<std::uint32_t> slot(cells[cellIndex(px, py)]);
  std::uint32_t cur = slot.load(std::memory_order_relaxed);
  while (bits < cur && !slot.compare_exchange_weak(cur, bits, std::memory_order_relaxed)) {
  }
}

void DepthBuffer::insert(float px, float py, float z) {
  if (inRegion(px, py)) insertInRegion(px, py, z);
}

DepthBuffer::DepthBuffer(const PointSet& points, const Camera& camera, PixelRegion region,
                         VisibilityOptions options)
    : DepthBuffer(camera, region, options) {
  if (depth_.empty()) return;
  const Projector proj(camera);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.count, 1 << 14),
                    [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const float* p = points.xyz + 3 * i;
      float px, py;
      const bool front = proj.project(p, px, py);
      if (front & inRegion(px, py) & points.isShown(i)) insertInRegion(px, py, proj.depth(p));
    }
  });
}

float DepthBuffer::nearest(float px, float py) const {
  if (!(px >= x0_ && px < x1_ && py >= y0_ && py < y1_)) return kInf;
  return depth_[cellIndex(px, py)];
}

bool DepthBuffer::visible(float px, float py, float depth) const {
  const float z = nearest(px, py);
  return z != kInf && depth <= limit(z);
}

}  // namespace ghostlab::select
