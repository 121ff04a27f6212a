#pragma once
// Point-level outcome of a keep mask against a truth layer (simulator labels or hand
// labels). Points labelled unknown are left out of the ghost and other counts (they count
// in `points` and `removed` only): a hand-labelled session is scored on what was labelled.
//   ghosts removed %   = removed ghosts / ghosts                      (higher is better)
//   other removed %    = removed static / static                      (lower is better)
//   filtered %         = removed / all points
//   SA = 100 - other removed %  (static accuracy: static kept), DA = ghosts removed %
//   AA = sqrt(SA DA), HA = 2 SA DA / (SA + DA)   (the KTH DynamicMap benchmark's metrics)
// A percentage of an empty set is 0.
#include <cstddef>

#include "core/model/Labels.h"

namespace ghostlab {

struct GhostCounts {
  std::size_t points = 0, removed = 0;
  std::size_t ghosts = 0, ghostsRemoved = 0;
  std::size_t others = 0, othersRemoved = 0;
  std::size_t unknown = 0;

  double ghostsRemovedPct() const;
  double otherRemovedPct() const;
  double filteredPct() const;
  double sa() const { return 100.0 - otherRemovedPct(); }
  double da() const { return ghostsRemovedPct(); }
  double aa() const;
  double ha() const;
};

/// Throws std::invalid_argument when the layer and the mask differ in length.
GhostCounts countGhosts(const LabelLayer& truth, const Mask& keep);

}  // namespace ghostlab
