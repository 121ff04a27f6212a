#pragma once
// A recorded robot log (a ROS 1 bag, a rosbag2 folder, a lone .mcap or .db3), seen through
// its messages once they are decoded out of their wire format (ROS 1 serialization or ROS 2
// CDR). Everything from the decoded message onwards (robots by namespace, poses, tf, frames)
// is one code path for both ROS versions: RecordedLogSource. Plain C++: no ROS headers.
//
// Datatypes are given in ROS 1 spelling ("sensor_msgs/PointCloud2"); a ROS 2 log's
// "sensor_msgs/msg/PointCloud2" is reported as that (rosDatatype()).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/Progress.h"
#include "io/ros/PointCloudDecoder.h"
#include "io/ros/PoseTrack.h"
#include "io/ros/RosTopicMap.h"

namespace ghostlab::io {

/// "sensor_msgs/msg/PointCloud2" -> "sensor_msgs/PointCloud2"; ROS 1 names unchanged.
std::string rosDatatype(const std::string& datatype);

enum class LogMessageKind : std::uint8_t {
  PointCloud2,    // cloud
  LaserScan,      // scan (MultiEchoLaserScan: its first echo)
  Odometry,       // pose (+ childFrame)
  PoseWithCovarianceStamped,  // pose
  PoseStamped,    // pose (covariance zero)
  Transforms,     // transforms (tf2_msgs/TFMessage, tf/tfMessage)
  String,         // text (std_msgs/String: GhostLab's team info, /robot_description)
  Other,          // a type GhostLab does not read: skipped
};

struct LogHeader {
  double stamp = 0;      // s, ROS time
  std::string frameId;
  std::uint32_t seq = 0;  // ROS 1 only (ROS 2 headers have none)
  bool hasSeq = false;
};

/// A sensor_msgs/LaserScan as recorded (ranges in metres, angles in radians).
struct LaserScanData {
  float angleMin = 0, angleMax = 0, angleIncrement = 0;
  float timeIncrement = 0, scanTime = 0;
  float rangeMin = 0, rangeMax = 0;
  std::vector<float> ranges, intensities;
};

struct LogTransform {
  std::string parent, child;
  Eigen::Isometry3d parentFromChild = Eigen::Isometry3d::Identity();
  double stamp = 0;
};

/// One decoded message. Only the members of its kind are filled. `cloud` points into bytes
/// the cursor owns until its next call.
struct LogMessage {
  std::string topic;
  std::string datatype;  // ROS 1 spelling
  double logTime = 0;    // s: when the recorder wrote it
  std::size_t index = 0; // the message's position on its topic (0-based), for errors
  LogMessageKind kind = LogMessageKind::Other;
  LogHeader header;
  CloudView cloud;
  LaserScanData scan;
  StampedPose pose;
  std::string childFrame;  // Odometry's child_frame_id
  std::vector<LogTransform> transforms;
  std::string text;
};

/// Reads the messages of a set of topics in log-time order, one at a time.
class LogCursor {
 public:
  virtual ~LogCursor() = default;
  /// The next message, decoded; false at the end. Throws std::runtime_error naming the file,
  /// the topic, the message index and the problem for a message that cannot be decoded.
  virtual bool next(LogMessage& out) = 0;
};

/// How a cursor will be read: to its end (a reader may read ahead on other threads), or for
/// its first few messages only (it reads no more than it must).
enum class ReadPattern : std::uint8_t { Stream, Head };

class RecordedLog {
 public:
  virtual ~RecordedLog() = default;
  /// The file or folder, for messages.
  virtual std::string path() const = 0;
  /// Every topic with its datatype (ROS 1 spelling), in the order the log lists them.
  virtual std::vector<TopicInfo> topics() const = 0;
  /// Messages on a topic (0 if unknown), for progress and frame counts.
  virtual std::size_t messageCount(const std::string& topic) const = 0;
  /// A cursor over the messages of `topics`, in log-time order.
  virtual std::unique_ptr<LogCursor> read(const std::vector<std::string>& topics,
                                          ReadPattern pattern = ReadPattern::Stream) const = 0;
  /// Lines worth telling the user about the log as a whole (a log cut short, a message that
  /// was skipped); empty when there is nothing to say.
  virtual std::vector<std::string> warnings() const { return {}; }
};

}  // namespace ghostlab::io
