#pragma once
// A ROS 1 bag as a RecordedLog: its connections as topics, its messages decoded from ROS 1
// serialization into LogMessage. Pimpl: no ROS header here.
#include <memory>
#include <string>

#include "io/ros/RecordedLog.h"

namespace ghostlab::io {

class RosBagLog : public RecordedLog {
 public:
  /// Throws std::runtime_error "<path>: not a readable ROS bag (...)".
  explicit RosBagLog(const std::string& path);
  ~RosBagLog() override;

  std::string path() const override;
  std::vector<TopicInfo> topics() const override;
  std::size_t messageCount(const std::string& topic) const override;
  std::unique_ptr<LogCursor> read(const std::vector<std::string>& topics,
                                  ReadPattern pattern = ReadPattern::Stream) const override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::io
