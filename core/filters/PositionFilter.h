#pragma once
// Robot-based position filter (seed 1, eq. 6): for a point scanned by R1 at time t and each
// team-mate R2 at its estimated position r at t, remove p when |p - r| < k sigma_r, sigma_r
// a constant from R2's size. Here r is lifted to the middle of R2's height (body, mast and
// beacon) so the sphere is centred on the robot, and sigma_r defaults to R2's footprint
// radius (half the body's diagonal).
#include "core/filters/Filter.h"

namespace ghostlab {

struct PositionParams {
  float k = 1.25f;
  float sigma = 0.0f;  // sigma_r (m); 0 = each team-mate's footprint radius
};

class PositionFilter : public FilterWith<PositionParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "position"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<PositionFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
};

}  // namespace ghostlab
