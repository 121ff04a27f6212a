// ROS 2 messages in CDR, as the MCAP and rosbag2 readers and the Foxglove client decode
// them. The input's first byte picks the message type; the rest is the serialized message.
// A decoded cloud goes on through the PointCloud2 decoder, a scan through the scan's points.
#include <array>

#include "io/ros/LaserScanPoints.h"
#include "io/ros/RecordedLog.h"
#include "io/ros2/CdrMessages.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::array<const char*, 7> kTypes{"sensor_msgs/PointCloud2", "sensor_msgs/LaserScan", "nav_msgs/Odometry",
                                                 "geometry_msgs/PoseWithCovarianceStamped", "geometry_msgs/PoseStamped",
                                                 "tf2_msgs/TFMessage", "std_msgs/String"};
  if (size < 1) return 0;
  ghostlab::io::LogMessage m;
  m.topic = "/fuzz";
  m.datatype = kTypes[data[0] % kTypes.size()];
  return ghostlab::fuzz::readOrRefuse([&] {
    ghostlab::io::ros2::decodeCdrMessage(data + 1, size - 1, m);
    if (m.kind == ghostlab::io::LogMessageKind::PointCloud2) ghostlab::io::decodePointCloud(m.cloud);
    if (m.kind == ghostlab::io::LogMessageKind::LaserScan) ghostlab::io::laserScanPoints(m.scan, m.header.stamp);
  });
}
