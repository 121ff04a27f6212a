#include "io/ros2/Rosbag2Log.h"

#include <algorithm>
#include <map>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "io/ros2/Db3Log.h"
#include "io/ros2/McapLog.h"

namespace ghostlab::io::ros2 {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

/// Merges the files' cursors by log time (file order among equal times).
class MergedCursor : public LogCursor {
 public:
  MergedCursor(const std::vector<std::unique_ptr<RecordedLog>>& files, const std::vector<std::string>& topics,
               ReadPattern pattern) {
    for (const auto& f : files) cursors_.push_back(f->read(topics, pattern));
    heads_.resize(cursors_.size());
    live_.assign(cursors_.size(), true);
    for (std::size_t i = 0; i < cursors_.size(); ++i) live_[i] = cursors_[i]->next(heads_[i]);
  }

  bool next(LogMessage& out) override {
    // The message handed out last points into its cursor's bytes: only now move that cursor on.
    if (taken_ < cursors_.size()) {
      live_[taken_] = cursors_[taken_]->next(heads_[taken_]);
      taken_ = cursors_.size();
    }
    std::size_t best = cursors_.size();
    for (std::size_t i = 0; i < cursors_.size(); ++i)
      if (live_[i] && (best == cursors_.size() || heads_[i].logTime < heads_[best].logTime)) best = i;
    if (best == cursors_.size()) return false;
    out = std::move(heads_[best]);
    out.index = counts_[out.topic]++;
    taken_ = best;
    return true;
  }

 private:
  std::vector<std::unique_ptr<LogCursor>> cursors_;
  std::vector<LogMessage> heads_;
  std::vector<bool> live_;
  std::size_t taken_ = std::size_t(-1);
  std::map<std::string, std::size_t> counts_;
};

}  // namespace

Rosbag2Log::Rosbag2Log(const std::filesystem::path& folder) : path_(folder.string()) {
  const std::filesystem::path meta = folder / "metadata.yaml";
  auto fail = [&](const std::string& what) { throw std::runtime_error(meta.string() + ": " + what); };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(meta, ec)) throw std::runtime_error(path_ + ": no metadata.yaml in the folder");
  YAML::Node root;
  try {
    root = YAML::LoadFile(meta.string());
  } catch (const YAML::Exception& e) {
    fail("not YAML (" + e.msg + " at line " + std::to_string(e.mark.line + 1) + ")");
  }
  const YAML::Node info = root["rosbag2_bagfile_information"];
  if (!info || !info.IsMap()) fail("key 'rosbag2_bagfile_information' is missing");
  std::vector<std::string> files;
  std::string storage, compression, mode;
  try {
    if (info["storage_identifier"]) storage = info["storage_identifier"].as<std::string>();
    if (info["compression_format"]) compression = info["compression_format"].as<std::string>();
    if (info["compression_mode"]) mode = lower(info["compression_mode"].as<std::string>());
    const YAML::Node paths = info["relative_file_paths"];
    if (!paths || !paths.IsSequence()) fail("key 'relative_file_paths' is missing or not a list");
    for (const YAML::Node& p : paths) files.push_back(p.as<std::string>());
  } catch (const YAML::Exception& e) {
    fail("bad value (" + e.msg + ")");
  }
  if (files.empty()) fail("'relative_file_paths' lists no storage file");
  if (!compression.empty() && compression != "zstd") fail("compression_format '" + compression + "' is not read (only zstd)");
  const bool zstdMessages = !compression.empty() && mode == "message";
  const bool zstdFiles = !compression.empty() && mode == "file";
  for (const std::string& rel : files) {
    std::filesystem::path file = folder / rel;
    if (!std::filesystem::is_regular_file(file, ec)) fail("storage file '" + rel + "' does not exist");
    if (zstdFiles) {
      copies_.push_back(std::make_unique<ZstdFileCopy>(file));
      warnings_.push_back(file.string() + ": zstd-compressed whole (compression_mode FILE): read from a decompressed copy (" +
                          std::to_string((copies_.back()->size() + (1 << 19)) >> 20) + " MB) in the temporary folder");
      file = copies_.back()->path();
    }
    const std::string ext = lower(file.extension().string());
    if (ext == ".mcap") {
      if (zstdMessages) fail("compression_mode MESSAGE with MCAP storage is not read");
      files_.push_back(std::make_unique<McapLog>(file));
    } else if (ext == ".db3") {
      files_.push_back(std::make_unique<Db3Log>(file, zstdMessages));
    } else {
      fail("storage file '" + rel + "' is neither .mcap nor .db3 (storage_identifier '" + storage + "')");
    }
    for (const std::string& w : files_.back()->warnings()) warnings_.push_back(w);
  }
}

Rosbag2Log::~Rosbag2Log() = default;

std::string Rosbag2Log::path() const { return path_; }

std::vector<TopicInfo> Rosbag2Log::topics() const {
  std::vector<TopicInfo> out;
  for (const auto& f : files_)
    for (const TopicInfo& t : f->topics())
      if (std::none_of(out.begin(), out.end(), [&](const TopicInfo& x) { return x.topic == t.topic; })) out.push_back(t);
  return out;
}

std::size_t Rosbag2Log::messageCount(const std::string& topic) const {
  std::size_t n = 0;
  for (const auto& f : files_) n += f->messageCount(topic);
  return n;
}

std::unique_ptr<LogCursor> Rosbag2Log::read(const std::vector<std::string>& topics, ReadPattern pattern) const {
  return std::make_unique<MergedCursor>(files_, topics, pattern);
}

std::vector<std::string> Rosbag2Log::warnings() const { return warnings_; }

}  // namespace ghostlab::io::ros2
