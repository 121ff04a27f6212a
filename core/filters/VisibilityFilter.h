#pragma once
// Map-based visibility filter (seed 1, eq. 5): remove p when an occupied voxel lies below
// it in the same column. The column search is a height band so the literal rule and
// better ones can both be run: voxels from `gap` to `gap + depth` metres below p's voxel
// count (depth 0 = the whole column below, the paper's rule).
#include "core/filters/Filter.h"

namespace ghostlab {

struct VisibilityParams {
  float resolution = 0.1f;  // voxel edge r (m)
  float gap = 0.0f;         // skip this many metres directly below p's voxel (0 = none)
  float depth = 0.0f;       // search this far below the gap; 0 = down to the bottom
  int minCount = 1;         // a voxel is occupied with at least this many points
};

class VisibilityFilter : public FilterWith<VisibilityParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "visibility"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<VisibilityFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
};

}  // namespace ghostlab
