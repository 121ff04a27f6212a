#pragma once
// GhostLab's robot-body filter: a point scanned by R1 at time t is removed when it lies in a
// team-mate's body at t: the body box and the mast box (with its beacon) of RobotBody, placed
// at the team-mate's ESTIMATED pose and inflated by its pose uncertainty:
//   e = k (sqrt(largest eigenvalue of the x-y covariance) + sigma_theta * footprint radius) + margin
// grown on every horizontal side; `margin` also on top. The box starts `floorGap` above the
// floor so floor points at the robot's feet stay.
//
// With `beacons`, a team-mate whose beacon the frame itself sees (core/mapping/BeaconDetector,
// the sighting associated with the nearest mate within its box's reach) is placed at the
// sighted beacon instead: the sighting is measured in this frame, against the same pose the
// frame's points are registered with, so it carries neither robot's pose error (measured on
// mirror-team-hall: 1.1 cm from where the mate's points lie, against 42 cm for the
// estimate). Its box grows by the heading's uncertainty and the margin only. Mates the
// frame does not sight keep the inflated box; sensors without intensities sight nothing.
#include "core/filters/Filter.h"

namespace ghostlab {

struct BodyParams {
  float k = 3.0f;         // standard deviations of pose uncertainty
  float margin = 0.05f;   // fixed growth (m): sensor noise, sampling
  float floorGap = 0.03f; // boxes start at least this high (m)
  int beacons = 1;        // 1: a mate whose beacon this frame sees gets its box where the beacon is
};

class BodyFilter : public FilterWith<BodyParams> {
 public:
  using FilterWith::FilterWith;
  std::string name() const override { return "body"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<BodyFilter>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
};

}  // namespace ghostlab
