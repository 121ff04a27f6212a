// ROS 1 bags (records, chunks, connections, indexes, through rosbag_storage) and the
// messages in them, and last the whole open, as `ghostlab open run.bag` reads it.
#include "io/ros/RecordedLog.h"
#include "io/ros/RosBagLog.h"
#include "core/model/Session.h"
#include "io/PathOpener.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("log.bag", data, size);
  ghostlab::fuzz::readOrRefuse([&] {
    ghostlab::io::RosBagLog log(file.string());
    std::vector<std::string> topics;
    for (const auto& t : log.topics()) topics.push_back(t.topic);
    auto cursor = log.read(topics);
    ghostlab::io::LogMessage m;
    while (cursor->next(m))
      if (m.kind == ghostlab::io::LogMessageKind::PointCloud2) ghostlab::io::decodePointCloud(m.cloud);
  });
  // The whole open: topics mapped to robots, pose tracks, transforms, frames fused.
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::openPath(file); });
}
