#include "io/ros2/RandomAccessFile.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ghostlab::io::ros2 {

RandomAccessFile::RandomAccessFile(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  struct stat st {};
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    throw std::runtime_error(path + ": not a regular file");
  }
  size_ = std::uint64_t(st.st_size);
}

RandomAccessFile::~RandomAccessFile() {
  if (fd_ >= 0) ::close(fd_);
}

void RandomAccessFile::read(std::uint64_t offset, std::size_t n, std::uint8_t* out) const {
  if (offset > size_ || n > size_ - offset)
    throw std::runtime_error(path_ + ": " + std::to_string(n) + " bytes at byte " + std::to_string(offset) +
                             " run past the end of the file (" + std::to_string(size_) + " bytes)");
  std::size_t done = 0;
  while (done < n) {
    const ssize_t got = ::pread(fd_, out + done, n - done, off_t(offset + done));
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0)
      throw std::runtime_error(path_ + ": read failed at byte " + std::to_string(offset + done) + " (" +
                               (got < 0 ? std::strerror(errno) : "unexpected end of file") + ")");
    done += std::size_t(got);
  }
}

}  // namespace ghostlab::io::ros2
