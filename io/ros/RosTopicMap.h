#pragma once
// Which topics belong to which robot. By default robots are found by topic namespace: a
// sensor_msgs/PointCloud2 or LaserScan on /robot1/points makes robot "robot1", and
// /robot1/odom (nav_msgs/Odometry), /robot1/amcl_pose (geometry_msgs/PoseWithCovarianceStamped
// or PoseStamped), /robot1/ground_truth (Odometry with "truth" in its name) and
// /robot1/robot_description (std_msgs/String, the URDF) attach to it. A JSON config file
// overrides the mapping and the live ingest settings:
//   { "robots": [ { "name": "alpha", "points": "/a/cloud" | ["/a/c1", "/a/c2"],
//                   "odom": "/a/odom", "pose": "/a/pose", "truth": "/a/gt",
//                   "body_frame": "alpha/base_link", "sensor": "Stereo",
//                   "body": { "size": [0.5, 0.4, 0.6], "wheel_clearance": 0.05 } } ],
//     "reorder_window": 0.3, "stale_after": 2.0 }
// Plain C++ (no ROS headers).
#include <optional>
#include <string>
#include <vector>

#include "core/model/Robot.h"

namespace ghostlab::io {

enum class TopicRole : std::uint8_t { Cloud, Odometry, Pose, Truth, Tf, TfStatic, Team, Description, Ignored };

struct TopicInfo {
  std::string topic;
  std::string datatype;  // "sensor_msgs/PointCloud2", ...
};

struct RobotTopics {
  std::string name;
  std::vector<std::string> clouds;  // sensor topics: PointCloud2, LaserScan, MultiEchoLaserScan
  std::string odom, pose, truth;    // empty = none
  std::string description;          // the robot's own URDF topic (NS/robot_description), if any
  std::string bodyFrame;            // empty = the odometry's child_frame_id
  SensorKind sensor = SensorKind::Unknown;
  std::optional<RobotBody> body;    // from the config ("body": {"size": [l, w, h], ...})
};

struct RosConfig {
  std::vector<RobotTopics> robots;  // empty = discover by namespace
  double reorderWindow = 0.25;      // s: how long a live cloud waits for earlier ones
  double staleAfter = 2.0;          // s without a message before a robot is stale
};

/// Reads a config file. Throws std::runtime_error naming the file and the bad key.
RosConfig readRosConfig(const std::string& path);
/// Parses config JSON text; `source` names it in errors.
RosConfig parseRosConfig(const std::string& json, const std::string& source);

/// The team's topics, robot index = position in `robots`.
struct RosTopicMap {
  std::vector<RobotTopics> robots;
  std::string tfTopic = "/tf", tfStaticTopic = "/tf_static", teamTopic = "/ghostlab/session";
  std::string descriptionTopic = "/robot_description";  // the team's URDF when robots share one

  /// Role of a topic of the given type, or Ignored; `robot` gets its robot index.
  TopicRole roleOf(const std::string& topic, int& robot) const;
  /// Robots found by namespace among `topics` (sorted by name, digits compared as numbers).
  static RosTopicMap discover(const std::vector<TopicInfo>& topics);
  /// The mapping a config gives, or discovery when it lists no robots.
  static RosTopicMap make(const RosConfig& config, const std::vector<TopicInfo>& topics);
  /// Adds robots for topics not seen before (live discovery); returns how many were added.
  /// Never reorders or removes robots.
  std::size_t extend(const std::vector<TopicInfo>& topics);
  std::vector<std::string> subscribedTopics() const;
};

/// The robot namespace of a topic: its first component when it has two or more
/// ("/robot1/camera/points" -> "robot1"), "" otherwise.
std::string topicNamespace(const std::string& topic);

}  // namespace ghostlab::io
