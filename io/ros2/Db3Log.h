#pragma once
// A rosbag2 SQLite storage file (.db3, the default of Humble and older) as a RecordedLog.
// rosbag2's schema: topics(id, name, type, serialization_format, offered_qos_profiles, ...)
// and messages(id, topic_id, timestamp, data), timestamp in ns, data = CDR bytes (or a zstd
// frame of them when the bag was recorded with compression_mode MESSAGE).
#include <filesystem>
#include <memory>

#include "io/ros/RecordedLog.h"

namespace ghostlab::io::ros2 {

class Db3Log : public RecordedLog {
 public:
  /// Opens read-only. `zstdMessages`: each message's data is a zstd frame. Throws
  /// std::runtime_error "<file>: <problem>" for a file that is not a rosbag2 database.
  explicit Db3Log(const std::filesystem::path& file, bool zstdMessages = false);
  ~Db3Log() override;

  std::string path() const override;
  std::vector<TopicInfo> topics() const override;
  std::size_t messageCount(const std::string& topic) const override;
  std::unique_ptr<LogCursor> read(const std::vector<std::string>& topics,
                                  ReadPattern pattern = ReadPattern::Stream) const override;

  struct Topic {
    std::int64_t id = 0;
    std::string name, datatype, serialization;
    std::size_t count = 0;
  };

 private:
  std::string path_;
  bool zstdMessages_ = false;
  std::vector<Topic> topics_;
};

}  // namespace ghostlab::io::ros2
