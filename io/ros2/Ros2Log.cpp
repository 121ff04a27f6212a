#include "io/ros2/Ros2Log.h"

#include <algorithm>
#include <stdexcept>

#include "io/ros2/Db3Log.h"
#include "io/ros2/McapLog.h"
#include "io/ros2/Rosbag2Log.h"

namespace ghostlab::io {

namespace {

std::string extensionOf(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

}  // namespace

bool isRos2LogPath(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return std::filesystem::is_regular_file(path / "metadata.yaml", ec);
  const std::string e = extensionOf(path);
  return e == ".mcap" || e == ".db3";
}

std::unique_ptr<RecordedLog> openRos2Log(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    if (!std::filesystem::is_regular_file(path / "metadata.yaml", ec))
      throw std::runtime_error(path.string() + ": not a rosbag2 folder (no metadata.yaml)");
    return std::make_unique<ros2::Rosbag2Log>(path);
  }
  if (!std::filesystem::exists(path, ec)) throw std::runtime_error(path.string() + ": no such file or folder");
  const std::string e = extensionOf(path);
  if (e == ".mcap") return std::make_unique<ros2::McapLog>(path);
  if (e == ".db3") return std::make_unique<ros2::Db3Log>(path);
  throw std::runtime_error(path.string() + ": not a ROS 2 log (expected a folder with metadata.yaml, a .mcap or a .db3)");
}

}  // namespace ghostlab::io
