#pragma once
// GhostLab's robot-body filter: a point scanned by R1 at time t is removed when it lies in a
// team-mate's body at t: the body box and the mast box (with its beacon) of RobotBody, placed
// at the team-mate's ESTIMATED pose and inflated by its pose uncertainty:
//   e = k (sqrt(largest eigenvalue of the x-y covariance) + sigma_theta * footprint radius) + margin
// grown on every horizontal side; `margin` also on top. The box starts `floorGap` above the
// floor so floor points at the robot's feet stay.
#include "core/filters/Filter.h"

namespace ghostlab {

struct BodyParams {
  float k = 3.0f;         // standard deviations of pose uncertainty
  float margin = 0.05f;   // fixed growth (m): sensor noise, sampling
  float floorGap = 0.03f; // boxes start at least this high (m)
};

class BodyFilter : public FilterWith<BodyParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "body"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<BodyFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
};

}  // namespace ghostlab
