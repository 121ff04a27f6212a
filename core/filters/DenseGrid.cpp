#include "core/filters/DenseGrid.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace ghostlab {

Eigen::AlignedBox3f activeBounds(const FusedCloud& cloud, const Mask* active) {
  struct MinMax {
    float mn[3] = {INFINITY, INFINITY, INFINITY};
    float mx[3] = {-INFINITY, -INFINITY, -INFINITY};
  };
  const float* xyz = cloud.xyz.data();
  const std::uint8_t* act = active ? active->data() : nullptr;
  const MinMax r = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, cloud.size(), 1 << 16), MinMax{},
      [&](const tbb::blocked_range<std::size_t>& range, MinMax m) {
        std::size_t i = range.begin();
        if (!act) {
          // 16 points (48 floats) per step, lane j holding axis j % 3: the loop vectorises.
          constexpr std::size_t kLanes = 48;
          float mn[kLanes], mx[kLanes];
          for (std::size_t j = 0; j < kLanes; ++j) {
            mn[j] = m.mn[j % 3];
            mx[j] = m.mx[j % 3];
          }
          for (; i + 16 <= range.end(); i += 16) {
            const float* p = xyz + 3 * i;
            for (std::size_t j = 0; j < kLanes; ++j) {
              mn[j] = std::min(mn[j], p[j]);
              mx[j] = std::max(mx[j], p[j]);
            }
          }
          for (std::size_t j = 0; j < kLanes; ++j) {
            m.mn[j % 3] = std::min(m.mn[j % 3], mn[j]);
            m.mx[j % 3] = std::max(m.mx[j % 3], mx[j]);
          }
        }
        for (; i < range.end(); ++i) {
          if (act && !act[i]) continue;
          for (int a = 0; a < 3; ++a) {
            const float v = xyz[3 * i + std::size_t(a)];
            m.mn[a] = std::min(m.mn[a], v);
            m.mx[a] = std::max(m.mx[a], v);
          }
        }
        return m;
      },
      [](MinMax a, const MinMax& b) {
        for (int k = 0; k < 3; ++k) {
          a.mn[k] = std::min(a.mn[k], b.mn[k]);
          a.mx[k] = std::max(a.mx[k], b.mx[k]);
        }
        return a;
      });
  Eigen::AlignedBox3f box;  // empty
  if (r.mn[0] <= r.mx[0]) box = Eigen::AlignedBox3f(Eigen::Vector3f(r.mn[0], r.mn[1], r.mn[2]),
                                                    Eigen::Vector3f(r.mx[0], r.mx[1], r.mx[2]));
  return box;
}

std::size_t activeCount(const Mask* active, std::size_t n) {
  if (!active) return n;
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, 1 << 16), std::size_t(0),
      [&](const tbb::blocked_range<std::size_t>& r, std::size_t c) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) c += (*active)[i] != 0;
        return c;
      },
      [](std::size_t a, std::size_t b) { return a + b; });
}

}  // namespace ghostlab
