#pragma once
// Writes a session as a ROS 1 bag that `rosbag info` and `rosbag play` accept, so a
// (simulated) team can be played back as if live. Per robot NS (its name when that is a
// valid ROS name, else robotI):
//   /NS/points        sensor_msgs/PointCloud2 in frame NS/sensor: x y z float32 (sensor
//                     frame), rgb float32 (packed), intensity float32, and a uint8 "label"
//                     with the truth codes when the session has ground truth
//   /NS/odom          nav_msgs/Odometry, the dead-reckoned pose (NS/odom -> NS/base_link)
//   /NS/pose          geometry_msgs/PoseWithCovarianceStamped in "map": the fused body pose
//                     (sensorPose * mount^-1) with the planar covariance
//   /NS/ground_truth  nav_msgs/Odometry with the true pose, when known
//   /tf_static        tf2_msgs/TFMessage: NS/base_link -> NS/sensor (the mount)
//   /tf               the same mount again with every frame (tf1 habit), so a bag cut from
//                     the middle or a team joined late still has it
//   /ghostlab/session std_msgs/String: the team description (RosTeamInfo)
// Header stamps are `stampOrigin` + the frame's session stamp. Hand labels are not written.
#include <string>

#include "core/Progress.h"
#include "core/model/Session.h"

namespace ghostlab::io {

inline constexpr double kDefaultBagStampOrigin = 1.0e9;  // ROS time 0 is invalid in a bag

/// Throws std::runtime_error naming the file when it cannot be written.
void writeRosBag(const Session& session, const std::string& path, Progress* progress = nullptr,
                 double stampOrigin = kDefaultBagStampOrigin);
// Each robot's topic namespace: robotNamespaces (io/ros/RobotNamespaces.h).

}  // namespace ghostlab::io
