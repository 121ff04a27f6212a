#include "core/filters/EmptySpace.h"

#include <algorithm>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace ghostlab {

namespace {

// One axis of the transform over every line of cells along it: line l starts at
// start(l) and steps by `stride` for `len` cells.
template <class Start>
void transformLines(std::vector<std::uint8_t>& d, std::size_t lines, int len, std::size_t stride, Start start) {
  constexpr int K = EmptySpace::kCap;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, lines, 256), [&](const tbb::blocked_range<std::size_t>& r) {
    std::vector<std::uint8_t> in(static_cast<std::size_t>(len));
    for (std::size_t l = r.begin(); l < r.end(); ++l) {
      std::uint8_t* p = d.data() + start(l);
      for (int t = 0; t < len; ++t) in[std::size_t(t)] = p[std::size_t(t) * stride];
      for (int y = 0; y < len; ++y) {
        int best = in[std::size_t(y)];
        for (int k = 1; k < best; ++k) {  // max(k, in) < best needs k < best
          const int a = y - k >= 0 ? in[std::size_t(y - k)] : K;
          const int b = y + k < len ? in[std::size_t(y + k)] : K;
          const int m = std::max(k, std::min(a, b));
          if (m < best) best = m;
        }
        p[std::size_t(y) * stride] = std::uint8_t(best);
      }
    }
  });
}

}  // namespace

EmptySpace::EmptySpace(const DenseGrid& g, const OccupiedCells& occ) : distance(g.cells(), kCap) {
  if (g.cells() == 0) return;
  for (const std::uint32_t c : occ.list()) distance[c] = 0;
  const std::size_t nx = std::size_t(g.nx), ny = std::size_t(g.ny), nz = std::size_t(g.nz);
  transformLines(distance, ny * nz, g.nx, 1, [&](std::size_t l) { return l * nx; });
  transformLines(distance, nx * nz, g.ny, nx, [&](std::size_t l) { return (l % nx) + (l / nx) * nx * ny; });
  transformLines(distance, nx * ny, g.nz, nx * ny, [&](std::size_t l) { return l; });
}

}  // namespace ghostlab
