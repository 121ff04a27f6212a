#pragma once
// Writes that are never seen half-done. A file is written to a temporary file in the same
// directory, fsync'ed and renamed over the target; a directory is built as DIR.tmp-XXXXXX
// and swapped in whole. If the writer throws or the process dies before commit(), the
// previous file or directory is left exactly as it was (a stray temporary at worst).
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace ghostlab::io {

class AtomicFile {
 public:
  /// Opens a temporary file beside `target` (target's directory must exist).
  /// Throws std::runtime_error naming the file when it cannot.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Appends bytes; throws std::runtime_error naming the target on a write error.
  void write(const void* data, std::size_t size);
  void write(std::string_view s) { write(s.data(), s.size()); }
  /// fsync, close, rename over the target, fsync the directory. Once only.
  void commit();

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& temporaryPath() const { return temp_; }

 private:
  std::filesystem::path target_, temp_;
  int fd_ = -1;
  bool committed_ = false;
};

/// Writes `bytes` to `target` atomically (an AtomicFile written and committed).
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

/// Removes the temporaries an AtomicFile for `target` leaves when its process dies before
/// commit() (".NAME.tmp-XXXXXX" beside it). Only for a target that no live writer is
/// writing: the one that owns it, on opening it again after a crash. Returns how many.
std::size_t removeStrayTemporaries(const std::filesystem::path& target);

class AtomicDirectory {
 public:
  /// Creates an empty DIR.tmp-XXXXXX beside `target` (target's parent must exist).
  explicit AtomicDirectory(std::filesystem::path target);
  ~AtomicDirectory();  // removes the temporary directory unless committed
  AtomicDirectory(const AtomicDirectory&) = delete;
  AtomicDirectory& operator=(const AtomicDirectory&) = delete;

  /// Where to write the directory's contents.
  const std::filesystem::path& path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  /// Syncs the files written, then puts the directory in place of `target`: with an
  /// atomic exchange when the target exists (the old one is then removed), with a rename
  /// when it does not. Throws std::runtime_error naming the target on failure.
  void commit();
  /// `message` with the temporary folder's name replaced by the target's: an error met
  /// while writing inside names the file where the user will look for it, never DIR.tmp-XXXXXX.
  std::string named(std::string message) const;

 private:
  std::filesystem::path target_, temp_;
  bool committed_ = false;
};

}  // namespace ghostlab::io
