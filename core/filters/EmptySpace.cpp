#include "core/filters/EmptySpace.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace ghostlab {

namespace {

constexpr int K = EmptySpace::kCap;

// out[y] = min over |k| < K of max(|k|, in[y + k]) for `rows` rows of `width` bytes, `stride`
// bytes apart (rows outside count as K); out and in do not overlap.
void minOverRows(const std::uint8_t* in, std::uint8_t* out, int rows, std::size_t width, std::size_t stride) {
  for (int y = 0; y < rows; ++y) {
    std::uint8_t* o = out + std::size_t(y) * stride;
    std::copy(in + std::size_t(y) * stride, in + std::size_t(y) * stride + width, o);
    for (int k = 1; k < K; ++k) {
      const std::uint8_t kk = std::uint8_t(k);
      const std::uint8_t* a = y - k >= 0 ? in + std::size_t(y - k) * stride : nullptr;
      const std::uint8_t* b = y + k < rows ? in + std::size_t(y + k) * stride : nullptr;
      if (a && b)
        for (std::size_t x = 0; x < width; ++x) o[x] = std::min(o[x], std::max(kk, std::min(a[x], b[x])));
      else if (a || b) {
        const std::uint8_t* c = a ? a : b;
        for (std::size_t x = 0; x < width; ++x) o[x] = std::min(o[x], std::max(kk, c[x]));
      }
    }
  }
}

}  // namespace

EmptySpace::EmptySpace(const DenseGrid& g, const OccupiedCells& occ) : distance(g.cells(), kCap) {
  if (g.cells() == 0) return;
  const std::size_t nx = std::size_t(g.nx), ny = std::size_t(g.ny), nz = std::size_t(g.nz);
  const std::size_t slab = nx * ny;
  std::uint8_t* a = distance.data();
  std::vector<std::uint8_t> b(g.cells());
  // Along x: the distance to the nearest occupied cell of the row, capped.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, ny * nz, 64), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t l = r.begin(); l < r.end(); ++l) {
      std::uint8_t* row = a + l * nx;
      int d = K;
      for (std::size_t x = 0; x < nx; ++x) {
        d = occ.test(l * nx + x) ? 0 : std::min(d + 1, K);
        row[x] = std::uint8_t(d);
      }
      d = K;
      for (std::size_t x = nx; x-- > 0;) {
        d = row[x] == 0 ? 0 : std::min(d + 1, K);
        row[x] = std::uint8_t(std::min<int>(row[x], d));
      }
    }
  });
  // Along y (distance -> b), slab by slab; along z (b -> distance), one x-z plane per y.
  tbb::parallel_for(std::size_t(0), nz, [&](std::size_t z) {
    minOverRows(a + z * slab, b.data() + z * slab, int(ny), nx, nx);
  });
  tbb::parallel_for(std::size_t(0), ny, [&](std::size_t y) {
    minOverRows(b.data() + y * nx, a + y * nx, int(nz), nx, slab);
  });
}

}  // namespace ghostlab
