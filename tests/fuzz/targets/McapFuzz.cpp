// MCAP files (ROS 2 logs): the records, the chunks (zstd, lz4, none) and their indexes,
// through the reader's own message stream and then through the ROS 2 log on top of it
// (CDR decoding), and last the whole open, as `ghostlab open run.mcap` reads it.
#include <set>

#include "io/ros/RecordedLog.h"
#include "io/ros2/McapReader.h"
#include "io/ros2/Ros2Log.h"
#include "core/model/Session.h"
#include "io/PathOpener.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("log.mcap", data, size);
  ghostlab::fuzz::readOrRefuse([&] {
    ghostlab::io::ros2::McapReader reader(file);
    std::set<std::uint16_t> ids;
    for (const auto& c : reader.channels()) ids.insert(c.id);
    for (bool readAhead : {false, true}) {
      auto stream = reader.messages(ids, readAhead);
      ghostlab::io::ros2::McapMessage m;
      while (stream->next(m)) {}
    }
  });
  ghostlab::fuzz::readOrRefuse([&] {
    const auto log = ghostlab::io::openRos2Log(file);
    std::vector<std::string> topics;
    for (const auto& t : log->topics()) topics.push_back(t.topic);
    auto cursor = log->read(topics);
    ghostlab::io::LogMessage m;
    while (cursor->next(m))
      if (m.kind == ghostlab::io::LogMessageKind::PointCloud2) ghostlab::io::decodePointCloud(m.cloud);
  });
  // The whole open: topics mapped to robots, pose tracks, transforms, frames fused.
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::openPath(file); });
}
