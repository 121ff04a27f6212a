#pragma once
// Robot-based direction filter (seed 1, eq. 7): only the direction from R1 to each
// team-mate R2 is trusted. L is the line from R1's sensor to R2 (lifted to the middle of
// R2's height); remove p when d(p, L) <= d_r(p_L) tan(ha), with p_L the closest point of L
// to p and d_r(p_L) its distance from R1 (a cone of half-angle ha about L, apex at R1).
// The paper's cone is unbounded; `beyond` ends it that far past R2 (negative = unbounded),
// so walls behind a team-mate are not cut.
#include "core/filters/Filter.h"

namespace ghostlab {

struct DirectionParams {
  float halfAngleDeg = 10.0f;  // ha
  float beyond = 0.4f;         // metres past R2 the cone reaches; < 0 = unbounded
};

class DirectionFilter : public FilterWith<DirectionParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "direction"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<DirectionFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
};

}  // namespace ghostlab
