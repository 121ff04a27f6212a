#pragma once
// A robot as a log or a live team shows it, from whatever there is: GhostLab's team message,
// the topic-mapping config, the URDF (/robot_description), tf, and the robot's first sensor
// message. One function for recorded logs (RecordedLogSource) and live robots (LiveIngest),
// so the two make the same robot from the same messages. Plain C++.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/model/Robot.h"
#include "io/ros/RecordedLog.h"
#include "io/ros/RosTeamInfo.h"
#include "io/ros/TransformTree.h"

namespace ghostlab::io {

/// What the log said of one robot, for `info` and the Data panel.
struct RobotLogInfo {
  std::string mountSource;       // "tf", "URDF", "none" (sensor at the body origin), "" (clouds in the body frame)
  std::size_t missedBefore = 0;  // frames before the log's first, from the header seq
  std::string sensorTopic;       // the first sensor topic
};

struct RobotEvidence {
  int index = 0;                      // the robot's place in the team (its colour)
  std::string name;                   // topic namespace or config name
  std::string bodyFrame;              // the frame its pose is of ("NS/base_link")
  SensorKind configSensor = SensorKind::Unknown;
  std::optional<RobotBody> configBody;
  const TeamInfo* team = nullptr;     // GhostLab's team message, when there was one
  const std::string* urdf = nullptr;  // the URDF text, when there was one
  std::string urdfSource;             // where it came from, for messages
  // The first sensor message:
  std::string sensorTopic, sensorFrame;
  bool laserScan = false, organized = false;
  bool planar = false;  // a cloud whose points all lie in the sensor's x-y plane: a 2-D laser's
  std::optional<std::uint32_t> firstSeq;
  bool live = false;  // frames before the first were missed by a subscription, not a recorder
};

/// The frame a robot's pose is of when nothing names it: "NAME/base_link" ("base_link" unnamed).
inline std::string defaultBodyFrame(const std::string& robotName) {
  return robotName.empty() ? "base_link" : robotName + "/base_link";
}

/// A cloud of at least 3 points all within 1 mm of the sensor's x-y plane: what a 2-D laser
/// publishes as a PointCloud2.
bool liesInSensorPlane(const PointBuffer& points);

/// The robot (id left 0), with its body source, mount and sensor kind. URDF joints are added
/// to `tf` where tf does not already link the frame; lines for the user go to `notes`.
Robot describeRobot(const RobotEvidence& e, TransformTree& tf, RobotLogInfo& info, std::vector<std::string>& notes);

}  // namespace ghostlab::io
