// rosbag2 folders: metadata.yaml (yaml-cpp) and, after each "\n#storage\n" line in the
// input, one storage file, written as bag_<i>.db3 and as bag_<i>.db3.zstd, so the YAML picks
// the plain, MESSAGE-compressed or FILE-compressed reading. First the folder as a log
// (rosbag2's SQLite schema: topics, messages, CDR rows, plain or as zstd frames; split files
// merged in time), then the whole open, as `ghostlab open bag/` reads it.
#include <string>
#include <string_view>
#include <vector>

#include "core/model/Session.h"
#include "io/PathOpener.h"
#include "io/ros/PointCloudDecoder.h"
#include "io/ros/RecordedLog.h"
#include "io/ros2/Ros2Log.h"
#include "tests/fuzz/FuzzSupport.h"

namespace {

void readAll(const ghostlab::io::RecordedLog& log) {
  std::vector<std::string> topics;
  for (const auto& t : log.topics()) {
    topics.push_back(t.topic);
    log.messageCount(t.topic);
  }
  auto cursor = log.read(topics);
  ghostlab::io::LogMessage m;
  while (cursor->next(m))
    if (m.kind == ghostlab::io::LogMessageKind::PointCloud2) ghostlab::io::decodePointCloud(m.cloud);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path dir = ghostlab::fuzz::scratchDir() / "bag";
  std::error_code ec;
  fs::remove_all(dir, ec);
  auto [yaml, rest] = ghostlab::fuzz::splitAt(data, size, "\n#storage\n");
  ghostlab::fuzz::writeInput("bag/metadata.yaml", reinterpret_cast<const std::uint8_t*>(yaml.data()), yaml.size());
  for (std::size_t i = 0; !rest.empty() && i < 4; ++i) {
    const auto [file, next] = ghostlab::fuzz::splitAt(reinterpret_cast<const std::uint8_t*>(rest.data()), rest.size(), "\n#storage\n");
    const std::string name = "bag/bag_" + std::to_string(i) + ".db3";
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(file.data());
    ghostlab::fuzz::writeInput(name, bytes, file.size());
    ghostlab::fuzz::writeInput(name + ".zstd", bytes, file.size());
    rest = next;
  }
  ghostlab::fuzz::readOrRefuse([&] { readAll(*ghostlab::io::openRos2Log(dir)); });
  // The whole open: topics mapped to robots, pose tracks, transforms, frames fused.
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::openPath(dir); });
}
