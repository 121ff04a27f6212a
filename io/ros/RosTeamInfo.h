#pragma once
// What a bag cannot say in standard messages: the team's robots (name, sensor kind, body,
// colours), the room, the session name and the time origin. GhostLab's exporter writes it
// as JSON in a std_msgs/String on /ghostlab/session; bags from other tools lack it and the
// importer falls back to topic discovery. Plain C++ (no ROS headers).
#include <optional>
#include <string>
#include <vector>

#include "core/model/Robot.h"
#include "core/model/Room.h"

namespace ghostlab::io {

struct TeamInfo {
  std::string name;
  double stampOrigin = 0;               // ROS time (s) of session time 0
  std::vector<Robot> robots;            // robots[i].id == i
  std::vector<std::string> namespaces;  // topic namespace of each robot
  std::optional<Room> room;
};

std::string encodeTeamInfo(const TeamInfo& info);
/// Throws std::runtime_error naming `source` and the bad key.
TeamInfo decodeTeamInfo(const std::string& json, const std::string& source);

}  // namespace ghostlab::io
