#pragma once
// Writes a session as a ROS 2 log that Foxglove, `ros2 bag` and GhostLab read: an MCAP file
// (cdr messages, ros2msg schemas, zstd chunks, a summary with chunk and message indexes) or
// a rosbag2 folder (DIR/metadata.yaml + DIR/NAME_0.mcap). The topics are the ROS 1 bag's
// (io/ros/RosBagWriter.h), per robot NS (its name when that is a valid ROS name, else robotI):
//   /NS/points        sensor_msgs/msg/PointCloud2 in frame NS/sensor: x y z float32 (sensor
//                     frame), rgb float32 (packed 0x00RRGGBB), intensity float32, and a uint8
//                     "label" with the ground-truth codes when the session has them
//   /NS/odom          nav_msgs/msg/Odometry, the dead-reckoned pose (NS/odom -> NS/base_link)
//   /NS/pose          geometry_msgs/msg/PoseWithCovarianceStamped in "map": the fused body
//                     pose (sensorPose * mount^-1) with the planar covariance
//   /NS/ground_truth  nav_msgs/msg/Odometry with the true pose, when known
//   /tf_static        tf2_msgs/msg/TFMessage: NS/base_link -> NS/sensor (the mount)
//   /tf               the same mount again with every frame, so a log cut from the middle
//                     or a team joined late still has it
//   /ghostlab/session std_msgs/msg/String: the team description (io/ros/RosTeamInfo)
// Header stamps and log times are `stampOrigin` + the frame's session stamp. Hand labels are
// not written (as in the ROS 1 bag). Both writers are atomic (io/AtomicFile).
#include <filesystem>
#include <string>
#include <vector>

#include "core/Progress.h"
#include "core/model/Session.h"

namespace ghostlab::io {

inline constexpr double kDefaultRos2StampOrigin = 1.0e9;

/// Throws std::runtime_error naming the file when it cannot be written.
void writeMcapLog(const Session& session, const std::filesystem::path& file, Progress* progress = nullptr,
                  double stampOrigin = kDefaultRos2StampOrigin);
/// A rosbag2 folder with one MCAP storage file. Throws std::runtime_error naming the folder.
void writeRosbag2Log(const Session& session, const std::filesystem::path& folder, Progress* progress = nullptr,
                     double stampOrigin = kDefaultRos2StampOrigin);
// Each robot's topic namespace: robotNamespaces (io/ros/RobotNamespaces.h), as for ROS 1 bags.

}  // namespace ghostlab::io
