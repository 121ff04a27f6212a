#pragma once
// A lone .mcap file (or one storage file of a rosbag2 folder) as a RecordedLog: channels
// become topics (datatype from the ros2msg schema name, ROS 1 spelling), messages are
// decoded from CDR as they stream in log-time order.
#include <filesystem>
#include <memory>

#include "io/ros/RecordedLog.h"

namespace ghostlab::io::ros2 {

class McapReader;

class McapLog : public RecordedLog {
 public:
  /// Throws std::runtime_error "<file>: <problem>".
  explicit McapLog(const std::filesystem::path& file);
  ~McapLog() override;

  std::string path() const override;
  std::vector<TopicInfo> topics() const override;
  std::size_t messageCount(const std::string& topic) const override;
  std::unique_ptr<LogCursor> read(const std::vector<std::string>& topics,
                                  ReadPattern pattern = ReadPattern::Stream) const override;
  std::vector<std::string> warnings() const override;

 private:
  std::shared_ptr<McapReader> reader_;
};

}  // namespace ghostlab::io::ros2
