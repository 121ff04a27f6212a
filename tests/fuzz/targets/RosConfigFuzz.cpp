// The ROS topic config (`live --config FILE`): each robot's cloud, odometry, pose, truth and
// description topics, its body frame, body box and sensor, the reorder window and the
// staleness time.
#include "io/ros/RosTopicMap.h"
#include "tests/fuzz/FuzzSupport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ghostlab::fuzz::writeInput("ros-config.json", data, size);
  return ghostlab::fuzz::readOrRefuse([&] { ghostlab::io::readRosConfig(file.string()); });
}
