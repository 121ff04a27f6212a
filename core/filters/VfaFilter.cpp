#include "core/filters/VfaFilter.h"
#include "core/SimdClones.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "core/filters/ColourBlockBuilder.h"
#include "core/filters/SpotlightBuilder.h"

namespace ghostlab {

namespace {

constexpr std::size_t kBlock = 256;

// One block of points, de-interleaved so the per-box loops vectorise; built for AVX2 as
// well as the baseline (the loader picks the clone the CPU runs).
GHOSTLAB_AVX2_CLONES
void applyBlock(const float* xyz, const std::uint8_t* rgb, std::size_t n, const float* boxes,
                std::size_t nb, const std::uint8_t* blocks, std::size_t nc, std::uint8_t* keep) {
  alignas(64) float x[kBlock], y[kBlock], z[kBlock];
  alignas(64) std::uint8_t in[kBlock], r[kBlock], g[kBlock], b[kBlock];
  for (std::size_t j = 0; j < n; ++j) {
    x[j] = xyz[3 * j];
    y[j] = xyz[3 * j + 1];
    z[j] = xyz[3 * j + 2];
    in[j] = 0;
  }
  for (std::size_t k = 0; k < nb; ++k) {
    const float* bx = boxes + 6 * k;
    const float x0 = bx[0], y0 = bx[1], z0 = bx[2], x1 = bx[3], y1 = bx[4], z1 = bx[5];
    for (std::size_t j = 0; j < n; ++j)
      in[j] |= std::uint8_t((x[j] >= x0) & (x[j] <= x1) & (y[j] >= y0) & (y[j] <= y1) & (z[j] >= z0) &
                            (z[j] <= z1));
  }
  if (nc > 0) {
    for (std::size_t j = 0; j < n; ++j) {
      r[j] = rgb[3 * j];
      g[j] = rgb[3 * j + 1];
      b[j] = rgb[3 * j + 2];
    }
    for (std::size_t k = 0; k < nc; ++k) {
      const std::uint8_t* c = blocks + 6 * k;
      const std::uint8_t r0 = c[0], g0 = c[1], b0 = c[2], r1 = c[3], g1 = c[4], b1 = c[5];
      for (std::size_t j = 0; j < n; ++j)
        in[j] &= std::uint8_t(~((r[j] >= r0) & (r[j] <= r1) & (g[j] >= g0) & (g[j] <= g1) & (b[j] >= b0) &
                                (b[j] <= b1)) & 1);
    }
  }
  for (std::size_t j = 0; j < n; ++j) keep[j] = in[j];
}

}  // namespace

void VfaFilter::apply(const float* xyz, const std::uint8_t* rgb, std::size_t n,
                      const std::vector<Eigen::AlignedBox3f>& spotlights,
                      const std::vector<ColourBlock>& blocks, std::uint8_t* keep) {
  std::vector<float> bx;
  for (const auto& s : spotlights) {
    if (s.isEmpty()) continue;
    bx.insert(bx.end(), {s.min().x(), s.min().y(), s.min().z(), s.max().x(), s.max().y(), s.max().z()});
  }
  std::vector<std::uint8_t> cb;
  for (const auto& c : blocks) cb.insert(cb.end(), {c.min.r, c.min.g, c.min.b, c.max.r, c.max.g, c.max.b});
  const std::size_t nb = bx.size() / 6, nc = cb.size() / 6;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, (n + kBlock - 1) / kBlock, 64),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t blk = range.begin(); blk < range.end(); ++blk) {
                        const std::size_t i = blk * kBlock;
                        const std::size_t m = std::min(kBlock, n - i);
                        applyBlock(xyz + 3 * i, rgb + 3 * i, m, bx.data(), nb, cb.data(), nc, keep + i);
                      }
                    });
}

Mask VfaFilter::runOn(const Session& session, const Mask* active, Progress* progress) const {
  const std::vector<Eigen::AlignedBox3f> spf =
      params.autoSpotlights ? buildSpotlights(session, params.spotlight, active) : params.spotlights;
  const std::vector<ColourBlock> ibf =
      params.autoColourBlocks ? buildColourBlocks(session.robots, params.colour) : params.colourBlocks;
  reportProgress(progress, 0.5);
  const FusedCloud& cloud = session.cloud();
  Mask keep(cloud.size(), 0);
  apply(cloud.xyz.data(), cloud.rgb.data(), cloud.size(), spf, ibf, keep.data());
  if (active)
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] &= (*active)[i];
  reportProgress(progress, 1.0);
  return keep;
}

}  // namespace ghostlab
