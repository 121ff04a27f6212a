#pragma once
// A ROS 1 bag as a FrameSource: RecordedLogSource (robots, poses, tf, URDF, frames; shared
// with the ROS 2 logs) over RosBagLog (the bag's messages, decoded). A bag written by
// GhostLab (RosBagWriter) also carries the team description on /ghostlab/session, so
// robots, room and times come back as they were exported.
#include <string>

#include "io/ros/RecordedLogSource.h"

namespace ghostlab::io {

class RosBagSource : public RecordedLogSource {
 public:
  /// Throws std::runtime_error naming the file when it is not a readable bag or has no
  /// sensor topic for any robot.
  explicit RosBagSource(const std::string& path, const RosConfig& config = {});
  RosBagSource(const std::string& path, RecordedLogOptions options);
};

}  // namespace ghostlab::io
