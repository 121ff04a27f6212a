#include "io/AtomicFile.h"

#include <fcntl.h>
#include <stdio.h>  // renameat2, RENAME_EXCHANGE (glibc >= 2.28)
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace ghostlab::io {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const fs::path& p, const std::string& what, int err) {
  throw std::runtime_error(p.string() + ": " + what + ": " + std::strerror(err));
}

fs::path parentOf(const fs::path& p) {
  const fs::path parent = p.parent_path();
  return parent.empty() ? fs::path(".") : parent;
}

void syncPath(const fs::path& p, bool directory) {
  const int fd = ::open(p.c_str(), (directory ? O_DIRECTORY : 0) | O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: some filesystems refuse to open directories
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

std::size_t removeStrayTemporaries(const fs::path& target) {
  std::string prefix(".");
  prefix += target.filename().string();
  prefix += ".tmp-";
  const std::size_t nameLength = prefix.size() + 6;  // mkostemp's XXXXXX
  std::error_code ec;
  std::size_t removed = 0;
  for (fs::directory_iterator it(parentOf(target), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() != nameLength || name.compare(0, prefix.size(), prefix) != 0) continue;
    std::error_code fec;
    if (!it->is_regular_file(fec)) continue;
    if (fs::remove(it->path(), fec)) ++removed;
  }
  return removed;
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
  std::string hidden(".");  // (built step by step: GCC 12 warns falsely on "." + string)
  hidden += target_.filename().string();
  hidden += ".tmp-XXXXXX";
  std::string tmpl = (parentOf(target_) / hidden).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  fd_ = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd_ < 0) fail(target_, "cannot create a temporary file beside it", errno);
  temp_ = buf.data();
}

AtomicFile::~AtomicFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;
    fs::remove(temp_, ec);
  }
}

void AtomicFile::write(const void* data, std::size_t size) {
  if (fd_ < 0) throw std::logic_error(target_.string() + ": write after commit");
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd_, p, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(target_, "write failed", errno);
    }
    p += n;
    size -= std::size_t(n);
  }
}

void AtomicFile::commit() {
  if (committed_ || fd_ < 0) throw std::logic_error(target_.string() + ": committed twice");
  if (::fsync(fd_) != 0) fail(target_, "fsync failed", errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(target_, "close failed", errno);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) fail(target_, "cannot rename the temporary into place", errno);
  committed_ = true;
  syncPath(parentOf(target_), true);
}

void writeFileAtomically(const fs::path& target, std::string_view bytes) {
  AtomicFile f(target);
  f.write(bytes);
  f.commit();
}

AtomicDirectory::AtomicDirectory(fs::path target) : target_(std::move(target)) {
  // "dir/" has an empty filename; normalise so DIR.tmp sits beside DIR.
  if (target_.filename().empty()) target_ = target_.parent_path();
  std::string tmpl = (parentOf(target_) / (target_.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (!::mkdtemp(buf.data())) fail(target_, "cannot create a temporary directory beside it", errno);
  temp_ = buf.data();
}

AtomicDirectory::~AtomicDirectory() {
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;
    fs::remove_all(temp_, ec);
  }
}

void AtomicDirectory::commit() {
  if (committed_) throw std::logic_error(target_.string() + ": committed twice");
  // Sync every file and folder written, deepest first, so the swap publishes complete data.
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(temp_, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    syncPath(it->path(), it->is_directory());
  syncPath(temp_, true);

  std::error_code existsEc;
  if (fs::exists(target_, existsEc)) {
    if (!fs::is_directory(target_)) throw std::runtime_error(target_.string() + ": exists and is not a directory");
    if (::renameat2(AT_FDCWD, temp_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
      committed_ = true;
      // temp_ now holds the previous contents.
      fs::remove_all(temp_, ec);
    } else {
      // No atomic exchange on this filesystem: move the old one aside, then rename.
      const fs::path old = fs::path(temp_.string() + ".old");
      if (::rename(target_.c_str(), old.c_str()) != 0) fail(target_, "cannot move the previous directory aside", errno);
      if (::rename(temp_.c_str(), target_.c_str()) != 0) {
        const int err = errno;
        ::rename(old.c_str(), target_.c_str());
        fail(target_, "cannot rename the new directory into place", err);
      }
      committed_ = true;
      fs::remove_all(old, ec);
    }
  } else {
    if (::rename(temp_.c_str(), target_.c_str()) != 0) fail(target_, "cannot rename the new directory into place", errno);
    committed_ = true;
  }
  syncPath(parentOf(target_), true);
}

std::string AtomicDirectory::named(std::string message) const {
  const std::string temp = temp_.string(), target = target_.string();
  for (std::size_t at = message.find(temp); at != std::string::npos; at = message.find(temp, at + target.size()))
    message.replace(at, temp.size(), target);
  return message;
}

}  // namespace ghostlab::io
