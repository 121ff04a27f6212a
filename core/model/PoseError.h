#pragma once
// How far a session's poses are from the truth: the raw odometry and the filtered estimate
// of every frame that has a true pose, per robot and over the whole team.
#include <cstddef>
#include <vector>

#include "core/model/Session.h"

namespace ghostlab {

struct PoseErrorStats {
  std::size_t frames = 0;         // frames with a true pose
  double meanPosition = 0;        // mean planar position error (m)
  double rmsPosition = 0;         // root mean square of the same (m)
  double meanHeadingDeg = 0;      // mean absolute heading error (deg, wrapped to [0, 180])
};

struct RobotPoseError {
  int robot = 0;
  PoseErrorStats odometry, estimate;
};

struct PoseErrorReport {
  std::vector<RobotPoseError> robots;  // one per robot of the session, in id order
  PoseErrorStats odometry, estimate;   // over all frames of all robots
  bool known() const { return odometry.frames > 0; }
};

PoseErrorReport poseError(const Session& session);

}  // namespace ghostlab
