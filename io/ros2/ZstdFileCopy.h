#pragma once
// A storage file of a rosbag2 log in compression_mode FILE (the whole .mcap or .db3
// zstd-compressed, NAME_0.mcap.zstd), decompressed in a stream into a temporary file that
// is removed when this goes: SQLite and the MCAP reader need random access, which a zstd
// stream does not give. Memory stays at zstd's buffers; the disk holds the uncompressed
// file for as long as the log is open.
#include <cstdint>
#include <filesystem>

namespace ghostlab::io::ros2 {

class ZstdFileCopy {
 public:
  /// Decompresses `compressed` into a new file in `dir` (the system's temporary folder by
  /// default) named after it without ".zstd". Throws std::runtime_error "<file>: <problem>"
  /// (not zstd, damaged or cut short, the disk full).
  explicit ZstdFileCopy(const std::filesystem::path& compressed, const std::filesystem::path& dir = {});
  ~ZstdFileCopy();
  ZstdFileCopy(const ZstdFileCopy&) = delete;
  ZstdFileCopy& operator=(const ZstdFileCopy&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::uint64_t size() const { return size_; }

 private:
  std::filesystem::path folder_, path_;
  std::uint64_t size_ = 0;
};

}  // namespace ghostlab::io::ros2
