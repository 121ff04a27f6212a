#pragma once
// Decodes the ROS 2 messages GhostLab reads from their CDR bytes into a LogMessage:
// sensor_msgs/msg/PointCloud2, LaserScan, nav_msgs/msg/Odometry,
// geometry_msgs/msg/PoseWithCovarianceStamped, PoseStamped, tf2_msgs/msg/TFMessage,
// std_msgs/msg/String. Poses follow io/ros/RosConvert.h: normalised quaternion (identity
// for a zero one), the planar (x, y, yaw) block of the 6x6 covariance.
#include <cstddef>
#include <cstdint>
#include <string>

#include "io/ros/RecordedLog.h"

namespace ghostlab::io::ros2 {

/// The kind a datatype (ROS 1 spelling, see rosDatatype()) decodes to; Other if unread.
LogMessageKind kindOfDatatype(const std::string& datatype);

/// Sets out.kind from out.datatype and fills that kind's members from `data` (CDR with its
/// encapsulation header). `out.cloud.data` points into `data`. Throws CdrError (no file or
/// topic in the text: the caller adds them) when the bytes are short or not CDR_LE.
void decodeCdrMessage(const std::uint8_t* data, std::size_t size, LogMessage& out);

}  // namespace ghostlab::io::ros2
