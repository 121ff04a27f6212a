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

/// The cell of a coordinate in cell units on an axis of n cells, clamped into the grid.
/// Truncation, not std::floor: they differ only below 0, where the clamp gives 0 either way,
/// and without SSE4.1 (the x86-64 baseline) std::floor is a slow sequence, not one
/// instruction: it was about a tenth of the occupancy filter's time.
inline int cellOf(float u, int n) { return std::clamp(int(u), 0, n - 1); }

/// `from` and `to` are world points inside the grid's box. Returns the cells visited.
template <class Visit>
int walkGridRay(const DenseGrid& g, const Eigen::Vector3f& from, const Eigen::Vector3f& to, float stopShort,
                Visit&& visit) {
  // Cell units, relative to the grid origin.
  const Eigen::Vector3f o = (from - g.origin) * g.inv;
  const Eigen::Vector3f e = (to - g.origin) * g.inv;
  const int oc[3] = {cellOf(o.x(), g.nx), cellOf(o.y(), g.ny), cellOf(o.z(), g.nz)};
  const int ec[3] = {cellOf(e.x(), g.nx), cellOf(e.y(), g.ny), cellOf(e.z(), g.nz)};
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
    c[a] = cellOf(o[a], n[a]);
    ec[a] = cellOf(e[a], n[a]);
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
  // Scalars per axis (no arrays indexed by a variable in the loop: they would live in memory).
  struct Axis {
    int c, ec, step, left;
    float o, d, inv, tMax, tDelta;
    std::int64_t off;
  };
  const std::int64_t stride[3] = {1, std::int64_t(g.nx), std::int64_t(g.nx) * std::int64_t(g.ny)};
  Axis X{c[0], ec[0], step[0], left[0], o[0], d[0], inv[0], tMax[0], tDelta[0], step[0] * stride[0]};
  Axis Y{c[1], ec[1], step[1], left[1], o[1], d[1], inv[1], tMax[1], tDelta[1], step[1] * stride[1]};
  Axis Z{c[2], ec[2], step[2], left[2], o[2], d[2], inv[2], tMax[2], tDelta[2], step[2] * stride[2]};
  std::int64_t idx = X.c * stride[0] + Y.c * stride[1] + Z.c * stride[2];
  const std::uint8_t* dist = empty.distance.data();
  float t = 0.0f;
  int steps = 0;
  auto exitTime = [](const Axis& A, int D) {
    return A.left == 0 ? kInf : (float(A.step > 0 ? A.c + D : A.c - D + 1) - A.o) * A.inv;
  };
  auto relocate = [](Axis& A, bool exitAxis, int D, float tExit) {
    if (A.left == 0) return;
    int ca = exitAxis ? A.c + A.step * D : int(A.o + tExit * A.d);  // truncation: clamped just below
    ca = A.step > 0 ? std::clamp(ca, A.c, A.ec) : std::clamp(ca, A.ec, A.c);
    A.c = ca;
    A.left = std::abs(A.ec - ca);
    A.tMax = A.left == 0 ? kInf : std::max(tExit, (float(A.step > 0 ? ca + 1 : ca) - A.o) * A.inv);
  };
  auto advance = [](Axis& A, std::int64_t& idx) {
    idx += A.off;
    A.c += A.step;
    A.tMax = --A.left == 0 ? kInf : A.tMax + A.tDelta;
  };
  while ((X.left | Y.left | Z.left) != 0 && t <= tStop) {
    ++steps;
    const int D = dist[idx];
    if (D >= 3) {
      // Leave the empty cube [c - (D - 1), c + (D - 1)]: the first face the ray reaches.
      const float ex = exitTime(X, D), ey = exitTime(Y, D), ez = exitTime(Z, D);
      const float tExit = std::min(ex, std::min(ey, ez));
      if (!(tExit <= tStop)) break;
      const int axis = ex == tExit ? 0 : (ey == tExit ? 1 : 2);
      relocate(X, axis == 0, D, tExit);
      relocate(Y, axis == 1, D, tExit);
      relocate(Z, axis == 2, D, tExit);
      idx = X.c * stride[0] + Y.c * stride[1] + Z.c * stride[2];
      t = tExit;
      continue;
    }
    if (D == 0) visit(std::size_t(idx));
    if (X.tMax <= Y.tMax && X.tMax <= Z.tMax) {
      t = X.tMax;
      advance(X, idx);
    } else if (Y.tMax <= Z.tMax) {
      t = Y.tMax;
      advance(Y, idx);
    } else {
      t = Z.tMax;
      advance(Z, idx);
    }
  }
  return steps;
}

}  // namespace ghostlab
