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
#include "core/filters/EmptySpace.h"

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
      tDelta[a] = 0.0f;
      off[a] = 0;
      continue;
    }
    const bool up = ec[a] > oc[a];
    off[a] = up ? stride[a] : -stride[a];
    tDelta[a] = 1.0f / std::abs(d[a]);
    const float boundary = up ? float(oc[a] + 1) : float(oc[a]);
    tMax[a] = std::max(0.0f, (boundary - o[a]) / d[a]);
  }
  // Scalars and branch-free axis choice: the step order of a ray is data-dependent, so a
  // branch per step would be mispredicted about a third of the time.
  float tx = tMax[0], ty = tMax[1], tz = tMax[2];
  const float dx = tDelta[0], dy = tDelta[1], dz = tDelta[2];
  const std::int64_t ox = off[0], oy = off[1], oz = off[2];
  int lx = left[0], ly = left[1], lz = left[2];
  int remaining = lx + ly + lz;
  std::int64_t idx = stride[0] * oc[0] + stride[1] * oc[1] + stride[2] * oc[2];
  float t = 0.0f;
  int visited = 0;
  while (remaining > 0 && t <= tStop) {
    visit(std::size_t(idx));
    ++visited;
    const bool sx = (tx <= ty) & (tx <= tz);
    const bool sy = !sx & (ty <= tz);
    const bool sz = !sx & !sy;
    t = std::min(tx, std::min(ty, tz));
    idx += (sx ? ox : 0) + (sy ? oy : 0) + (sz ? oz : 0);
    lx -= int(sx);
    ly -= int(sy);
    lz -= int(sz);
    tx = lx == 0 ? kInf : tx + (sx ? dx : 0.0f);
    ty = ly == 0 ? kInf : ty + (sy ? dy : 0.0f);
    tz = lz == 0 ? kInf : tz + (sz ? dz : 0.0f);
    --remaining;
  }
  return visited;
}

/// The occupied cells (empty.distance == 0) the ray from `from` to `to` passes through, in
/// order, before the cell of `to` and not beyond `stopShort` metres before `to`: the same cells
/// as walkGridRay's that are occupied, but empty space is crossed in jumps (a cell at distance
/// D >= 3 from any occupied cell lets the ray leave the empty cube of half-width D - 1 around
/// it in one step). Returns the steps taken (cells looked at plus jumps).
template <class Visit>
int walkOccupiedOnRay(const DenseGrid& g, const EmptySpace& empty, const Eigen::Vector3f& from,
                      const Eigen::Vector3f& to, float stopShort, Visit&& visit) {
  const Eigen::Vector3f o = (from - g.origin) * g.inv;
  const Eigen::Vector3f e = (to - g.origin) * g.inv;
  const int n[3] = {g.nx, g.ny, g.nz};
  int c[3], ec[3], step[3], left[3];
  float tMax[3], tDelta[3], inv[3];
  const Eigen::Vector3f d = e - o;
  const float lengthCells = d.norm();
  if (!(lengthCells > 0.0f)) return 0;
  const float tStop = 1.0f - stopShort * g.inv / lengthCells;
  if (!(tStop > 0.0f)) return 0;
  constexpr float kInf = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    c[a] = std::clamp(int(std::floor(o[a])), 0, n[a] - 1);
    ec[a] = std::clamp(int(std::floor(e[a])), 0, n[a] - 1);
    left[a] = std::abs(ec[a] - c[a]);
    if (left[a] == 0 || d[a] == 0.0f) {
      left[a] = 0;
      step[a] = 0;
      inv[a] = 0.0f;
      tDelta[a] = 0.0f;
      tMax[a] = kInf;
      continue;
    }
    step[a] = ec[a] > c[a] ? 1 : -1;
    inv[a] = 1.0f / d[a];
    tDelta[a] = std::abs(inv[a]);
    tMax[a] = std::max(0.0f, (float(step[a] > 0 ? c[a] + 1 : c[a]) - o[a]) * inv[a]);
  }
  const std::int64_t stride[3] = {1, std::int64_t(g.nx), std::int64_t(g.nx) * std::int64_t(g.ny)};
  const std::int64_t off[3] = {step[0] * stride[0], step[1] * stride[1], step[2] * stride[2]};
  std::int64_t idx = c[0] * stride[0] + c[1] * stride[1] + c[2] * stride[2];
  int remaining = left[0] + left[1] + left[2];
  const std::uint8_t* dist = empty.distance.data();
  float t = 0.0f;
  int steps = 0;
  while (remaining > 0 && t <= tStop) {
    ++steps;
    const int D = dist[idx];
    if (D >= 3) {
      // Leave the empty cube [c - (D - 1), c + (D - 1)]: the first face the ray reaches.
      float tExit = kInf;
      int axis = 0;
      for (int a = 0; a < 3; ++a) {
        if (left[a] == 0) continue;
        const float face = float(step[a] > 0 ? c[a] + D : c[a] - D + 1);
        const float ta = (face - o[a]) * inv[a];
        if (ta < tExit) {
          tExit = ta;
          axis = a;
        }
      }
      if (!(tExit <= tStop)) break;
      for (int a = 0; a < 3; ++a) {
        if (left[a] == 0) continue;
        int ca;
        if (a == axis) {
          ca = c[a] + step[a] * D;
        } else {
          ca = int(std::floor(o[a] + tExit * d[a]));
          ca = step[a] > 0 ? std::clamp(ca, c[a], ec[a]) : std::clamp(ca, ec[a], c[a]);
        }
        ca = step[a] > 0 ? std::min(ca, ec[a]) : std::max(ca, ec[a]);
        c[a] = ca;
        left[a] = std::abs(ec[a] - ca);
        tMax[a] = left[a] == 0 ? kInf : std::max(tExit, (float(step[a] > 0 ? ca + 1 : ca) - o[a]) * inv[a]);
      }
      remaining = left[0] + left[1] + left[2];
      idx = c[0] * stride[0] + c[1] * stride[1] + c[2] * stride[2];
      t = tExit;
      continue;
    }
    if (D == 0) visit(std::size_t(idx));
    const int a = tMax[0] <= tMax[1] ? (tMax[0] <= tMax[2] ? 0 : 2) : (tMax[1] <= tMax[2] ? 1 : 2);
    t = tMax[a];
    idx += off[a];
    c[a] += step[a];
    tMax[a] = --left[a] == 0 ? kInf : tMax[a] + tDelta[a];
    --remaining;
  }
  return steps;
}

}  // namespace ghostlab
