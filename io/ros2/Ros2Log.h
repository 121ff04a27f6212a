#pragma once
// Opens a ROS 2 log: a rosbag2 folder (metadata.yaml), a lone .mcap or a lone .db3.
#include <filesystem>
#include <memory>

#include "io/ros/RecordedLog.h"

namespace ghostlab::io {

/// True for a folder holding metadata.yaml, or a file named *.mcap or *.db3.
bool isRos2LogPath(const std::filesystem::path& path);

/// Throws std::runtime_error "<path>: <problem>".
std::unique_ptr<RecordedLog> openRos2Log(const std::filesystem::path& path);

}  // namespace ghostlab::io
