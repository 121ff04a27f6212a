#include "io/PathOpener.h"

#include <stdexcept>

#include "io/CloudFileReader.h"
#include "io/KthLayout.h"
#include "io/SessionReader.h"
#include "io/ros/RecordedLogSource.h"
#include "io/ros2/Ros2Log.h"
#if GHOSTLAB_WITH_ROS
#include "io/ros/RosBagSource.h"
#endif

namespace ghostlab::io {

namespace fs = std::filesystem;

std::unique_ptr<FrameSource> openSource(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path.string() + ": no such file or directory");
  if (fs::is_directory(path, ec)) {
    if (SessionReader::isSessionDir(path)) return std::make_unique<SessionReader>(path);
    if (KthReader::isKthDir(path)) return std::make_unique<KthReader>(path);
    if (isRos2LogPath(path)) return std::make_unique<RecordedLogSource>(openRos2Log(path));
    throw std::runtime_error(path.string() +
                             ": not a session (no manifest.json), a KTH DynamicMap folder (no pcd/ folder) nor a "
                             "rosbag2 folder (no metadata.yaml)");
  }
  if (isRos2LogPath(path)) return std::make_unique<RecordedLogSource>(openRos2Log(path));  // .mcap, .db3
  if (path.filename() == "manifest.json") return std::make_unique<SessionReader>(path.parent_path().empty() ? fs::path(".") : path.parent_path());
#if GHOSTLAB_WITH_ROS
  if (path.extension() == ".bag") return std::make_unique<RosBagSource>(path.string());
#endif
  return std::make_unique<CloudFileReader>(path);
}

Session openPath(const fs::path& path, Progress* progress) {
  auto source = openSource(path);
  return readAll(*source, progress);
}

}  // namespace ghostlab::io
