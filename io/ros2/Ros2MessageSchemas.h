#pragma once
// The ROS 2 (Humble/Jazzy) .msg definitions of the messages GhostLab writes, in MCAP's
// `ros2msg` schema encoding: the type's own text, then each dependency after a line of 80
// '=' and "MSG: pkg/msg/Type", so that Foxglove, `ros2 bag` and rosmsg2 readers decode them.
#include <string>

namespace ghostlab::io::ros2 {

/// The schema text of `type` ("sensor_msgs/msg/PointCloud2"); throws std::invalid_argument
/// for a type GhostLab does not write.
std::string ros2msgSchema(const std::string& type);

}  // namespace ghostlab::io::ros2
