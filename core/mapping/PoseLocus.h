#pragma once
// The set of poses of a robot R that agree with one sighting, in the frame of the robot S
// whose pose is known (seed 2, Sec. II): a locus in (x, y, theta) with one free parameter t.
//   S sees R at range r, bearing b:  R's position known, heading free   (x_R, y_R, t)
//   R sees S at range s, bearing b:  R on a circle about S              (S + s (cos t, sin t), t + pi - b)
//   both see each other:             the relative pose is fixed        (one pose)
// Bearings are counter-clockwise from the observer's +x axis. The seed prints the circle's
// heading as pi - b - t; with t the direction from S to R and counter-clockwise bearings
// the heading that makes R see S at bearing b is t + pi - b, which is what this file uses.
#include <vector>

#include "core/mapping/Sighting.h"
#include "core/model/Pose2.h"

namespace ghostlab {

struct PoseLocus {
  enum class Kind { HeadingFree, Circle, Fixed };
  Kind kind = Kind::Fixed;
  double x = 0, y = 0;  // HeadingFree: R's position; Circle: S's position (the centre)
  double radius = 0;    // Circle: range from S to R
  double bearing = 0;   // Circle: bearing at which R sees S
  Pose2 fixed;          // Fixed: R's pose

  /// The pose for parameter t (ignored for Fixed).
  Pose2 at(double t) const;
  /// Poses along the locus for t = -pi, -pi + step, ... (< pi); one pose when Fixed.
  std::vector<Pose2> sample(double step) const;
};

/// Case 1: S (at observerPose) sees R; the sighting's observer is S.
PoseLocus locusFromSeenBy(const Pose2& observerPose, const Sighting& sSeesR);
/// Case 2: R sees S (at targetPose); the sighting's observer is R.
PoseLocus locusFromSeeing(const Pose2& targetPose, const Sighting& rSeesS);
/// Case 3: both see each other; S is at sPose. The separation used is the mean of the two
/// measured ranges.
PoseLocus locusFromMutual(const Pose2& sPose, const Sighting& sSeesR, const Sighting& rSeesS);

}  // namespace ghostlab
