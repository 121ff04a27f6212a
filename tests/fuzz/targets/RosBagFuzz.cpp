// ROS 1 bags (records, chunks, connections, indexes, through rosbag_storage) and the
// messages in them, and last the whole open, as `ghostlab open run.bag` reads it.
#include <rosbag/bag.h>

#include "io/ros/RecordedLog.h"
#include "io/ros/RosBagLog.h"
#include "core/model/Session.h"
#include "io/PathOpener.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One rosbag::Bag kept for the whole run. Every Bag loads rosbag's encryption plugin
  // library through pluginlib, and the last one destroyed unloads it: without this one,
  // each input dlopened and dlclosed that library, and the atexit entries its static
  // initialisers leave behind made libFuzzer run a whole leak check after every input
  // (7-12 inputs a second then, about 200 now). What an input's reads do is unchanged.
  static const rosbag::Bag keepsRosbagsPluginLoaded;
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
