#pragma once
// A rosbag2 folder: metadata.yaml (rosbag2_bagfile_information: storage_identifier,
// relative_file_paths, compression_format/compression_mode) beside one or more storage
// files (.mcap or .db3). A split log reads as one: topics listed once, counts summed,
// messages merged in log time across the files; each message's index counts on its topic
// over the whole log. compression_mode MESSAGE (.db3 rows of zstd frames) is read in place;
// compression_mode FILE (NAME_0.db3.zstd, NAME_0.mcap.zstd) through a decompressed copy of
// each storage file in the temporary folder (io/ros2/ZstdFileCopy), removed on close.
#include <filesystem>
#include <memory>

#include "io/ros/RecordedLog.h"
#include "io/ros2/ZstdFileCopy.h"

namespace ghostlab::io::ros2 {

class Rosbag2Log : public RecordedLog {
 public:
  /// `folder` holds metadata.yaml. Throws std::runtime_error "<path>: <problem>".
  explicit Rosbag2Log(const std::filesystem::path& folder);
  ~Rosbag2Log() override;

  std::string path() const override;
  std::vector<TopicInfo> topics() const override;
  std::size_t messageCount(const std::string& topic) const override;
  std::unique_ptr<LogCursor> read(const std::vector<std::string>& topics,
                                  ReadPattern pattern = ReadPattern::Stream) const override;
  std::vector<std::string> warnings() const override;
  /// The storage files, in the order metadata.yaml lists them.
  const std::vector<std::unique_ptr<RecordedLog>>& files() const { return files_; }

 private:
  std::string path_;
  std::vector<std::unique_ptr<ZstdFileCopy>> copies_;  // before files_: removed after they close
  std::vector<std::unique_ptr<RecordedLog>> files_;
  std::vector<std::string> warnings_;
};

}  // namespace ghostlab::io::ros2
