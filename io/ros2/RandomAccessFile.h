#pragma once
// A read-only file read at explicit offsets (pread), with its size known up front so every
// length a file claims can be checked against what is really there.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ghostlab::io::ros2 {

class RandomAccessFile {
 public:
  /// Throws std::runtime_error "<path>: <reason>" when the file cannot be opened.
  explicit RandomAccessFile(const std::string& path);
  ~RandomAccessFile();
  RandomAccessFile(const RandomAccessFile&) = delete;
  RandomAccessFile& operator=(const RandomAccessFile&) = delete;

  std::uint64_t size() const { return size_; }
  const std::string& path() const { return path_; }
  /// Reads exactly `n` bytes at `offset` into `out`; throws when they are not all there.
  void read(std::uint64_t offset, std::size_t n, std::uint8_t* out) const;
  void read(std::uint64_t offset, std::size_t n, std::vector<std::uint8_t>& out) const {
    out.resize(n);
    read(offset, n, out.data());
  }

 private:
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace ghostlab::io::ros2
