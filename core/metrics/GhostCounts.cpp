#include "core/metrics/GhostCounts.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

namespace ghostlab {

namespace {
double pct(std::size_t a, std::size_t b) { return b == 0 ? 0.0 : 100.0 * double(a) / double(b); }
}  // namespace

double GhostCounts::ghostsRemovedPct() const { return pct(ghostsRemoved, ghosts); }
double GhostCounts::otherRemovedPct() const { return pct(othersRemoved, others); }
double GhostCounts::filteredPct() const { return pct(removed, points); }
double GhostCounts::aa() const { return std::sqrt(sa() * da()); }
double GhostCounts::ha() const {
  const double s = sa(), d = da();
  return s + d > 0 ? 2.0 * s * d / (s + d) : 0.0;
}

GhostCounts countGhosts(const LabelLayer& truth, const Mask& keep) {
  if (truth.size() != keep.size())
    throw std::invalid_argument("metrics: truth layer has " + std::to_string(truth.size()) + " labels for a mask of " +
                                std::to_string(keep.size()) + " points");
  return tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, keep.size(), 1 << 16), GhostCounts{},
      [&](const tbb::blocked_range<std::size_t>& r, GhostCounts c) {
        for (std::size_t i = r.begin(); i < r.end(); ++i) {
          const LabelCode l = truth.codes[i];
          const bool rem = keep[i] == 0;
          c.points += 1;
          c.removed += rem;
          if (label::isGhost(l)) {
            c.ghosts += 1;
            c.ghostsRemoved += rem;
          } else if (label::isStatic(l)) {
            c.others += 1;
            c.othersRemoved += rem;
          } else {
            c.unknown += 1;
          }
        }
        return c;
      },
      [](GhostCounts a, const GhostCounts& b) {
        a.points += b.points;
        a.removed += b.removed;
        a.ghosts += b.ghosts;
        a.ghostsRemoved += b.ghostsRemoved;
        a.others += b.others;
        a.othersRemoved += b.othersRemoved;
        a.unknown += b.unknown;
        return a;
      });
}

}  // namespace ghostlab
