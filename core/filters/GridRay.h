#pragma once
// A ray walked through a DenseGrid by flat cell index (Amanatides & Woo's 3-D DDA with an
// integer step budget per axis): from the cell of `from` towards the cell of `to`, visiting
// each cell in order and never the cell of `to`. Each axis takes exactly as many steps as
// the two cells are apart on it, so the walk stays inside the box spanned by the two cells
// (no bounds tests in the loop, whatever the float rounding) and ends in the end cell.
// Cells entered beyond `stopShort` metres before `to` are not visited.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>

#include "core/filters/DenseGrid.h"

namespace ghostlab {

/// `from` and `to` are world points inside the grid's box. Returns the cells visited.
template <class Visit>
int walkGridRay(const DenseGrid& g, const Eigen::Vector3f& from, const Eigen::Vector3f& to, float stopShort,
                Visit&& visit) {
  // Cell units, relative to the grid origin.
  const Eigen::Vector3f o = (from - g.origin) * g.inv;
  const Eigen::Vector3f e = (to - g.origin) * g.inv;
  const int oc[3] = {std::clamp(int(std::floor(o.x())), 0, g.nx - 1), std::clamp(int(std::floor(o.y())), 0, g.ny - 1),
                     std::clamp(int(std::floor(o.z())), 0, g.nz - 1)};
  const int ec[3] = {std::clamp(int(std::floor(e.x())), 0, g.nx - 1), std::clamp(int(std::floor(e.y())), 0, g.ny - 1),
                     std::clamp(int(std::floor(e.z())), 0, g.nz - 1)};
  const Eigen::Vector3f d = e - o;
  const float lengthCells = d.norm();
  if (!(lengthCells > 0.0f)) return 0;
  const float tStop = 1.0f - stopShort * g.inv / lengthCells;  // ray parameter, 0 at from, 1 at to
  if (!(tStop > 0.0f)) return 0;
  const std::int64_t stride[3] = {1, std::int64_t(g.nx), std::int64_t(g.nx) * std::int64_t(g.ny)};
  constexpr float kInf = std::numeric_limits<float>::infinity();
  float tMax[3], tDelta[3];
  std::int64_t off[3];
  int left[3];
  for (int a = 0; a < 3; ++a) {
    left[a] = std::abs(ec[a] - oc[a]);
    if (left[a] == 0 || d[a] == 0.0f) {
      left[a] = 0;
      tMax[a] = kInf;
      tDelta[a] = kInf;
      off[a] = 0;
      continue;
    }
    const bool up = ec[a] > oc[a];
    off[a] = up ? stride[a] : -stride[a];
    tDelta[a] = 1.0f / std::abs(d[a]);
    const float boundary = up ? float(oc[a] + 1) : float(oc[a]);
    tMax[a] = std::max(0.0f, (boundary - o[a]) / d[a]);
  }
  int remaining = left[0] + left[1] + left[2];
  std::int64_t idx = stride[0] * oc[0] + stride[1] * oc[1] + stride[2] * oc[2];
  float t = 0.0f;
  int visited = 0;
  while (remaining > 0 && t <= tStop) {
    visit(std::size_t(idx));
    ++visited;
    const int a = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
    t = tMax[a];
    idx += off[a];
    tMax[a] = --left[a] == 0 ? kInf : tMax[a] + tDelta[a];
    --remaining;
  }
  return visited;
}

}  // namespace ghostlab
