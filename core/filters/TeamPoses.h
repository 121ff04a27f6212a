#pragma once
// For every frame, where its robot's team-mates were at that frame's time, from their
// ESTIMATED poses (Session::estimatedPoseAt) with the covariance of the team-mate's frame
// nearest in time. The robot-based filters (position, direction, body) read this, once per
// frame, so their per-point loops are plain arithmetic.
#include <Eigen/Core>
#include <vector>

#include "core/model/Pose2.h"
#include "core/model/Session.h"

namespace ghostlab {

struct TeamMatePose {
  int robot = 0;
  Pose2 pose;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
};

struct FrameTeam {
  Eigen::Vector3f sensorOrigin = Eigen::Vector3f::Zero();  // this frame's sensor, world frame
  std::vector<TeamMatePose> mates;                          // every other robot with frames
};

/// One entry per session frame.
std::vector<FrameTeam> teamPosesByFrame(const Session& session);

}  // namespace ghostlab
