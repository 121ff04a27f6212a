#pragma once
// What every fuzz target shares: the input as a file (the readers open paths, and some map
// them, so the bytes take the same way in as a user's file), and the rule that tells a
// reader's answer to bad input from a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <new>
#include <string>
#include <string_view>
#include <unistd.h>

namespace ghostlab::fuzz {

/// A folder of this process's own (on /dev/shm when there is one, so a run of millions of
/// inputs does not write to disk), removed when the process exits normally.
inline const std::filesystem::path& scratchDir() {
  struct Dir {
    std::filesystem::path path;
    Dir() {
      std::error_code ec;
      const std::filesystem::path base =
          std::filesystem::is_directory("/dev/shm", ec) ? std::filesystem::path("/dev/shm") : std::filesystem::temp_directory_path();
      path = base / ("ghostlab-fuzz-" + std::to_string(::getpid()));
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

/// Writes `size` bytes to `name` inside the scratch folder (sub-folders made as needed).
inline std::filesystem::path writeInput(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratchDir() / name;
  std::filesystem::create_directories(p.parent_path());
  std::ofstream f(p, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return p;
}

/// Runs `read` on one input. An exception with a message is the reader refusing bad input,
/// as it should; everything else is a finding and aborts, so libFuzzer keeps the input:
/// - std::bad_alloc: something allocated what the input claims, not what it holds;
/// - an exception with an empty message: the user would get an error that says nothing.
/// (Memory errors, undefined behaviour, leaks, hangs and out-of-memory are found by the
/// sanitizers and libFuzzer themselves.)
/// In the regression suite's seed-corpus case the seeds are well-formed files: there a
/// refusal is rethrown, so a seed a reader cannot read fails the test with its message.
inline bool& refusalsRethrown() {
  static bool rethrown = false;
  return rethrown;
}

template <class Read>
int readOrRefuse(Read&& read) {
  try {
    read();
  } catch (const std::bad_alloc&) {
    std::fputs("finding: std::bad_alloc (an allocation sized by the input's claim)\n", stderr);
    std::abort();
  } catch (const std::exception& e) {
    if (std::string_view(e.what()).empty()) {
      std::fputs("finding: an error without a message\n", stderr);
      std::abort();
    }
    if (refusalsRethrown()) throw;
  }
  return 0;
}

/// Splits the input at the first `marker`: targets that read two files (a scan and its
/// robot_ids.txt) take both from one input.
inline std::pair<std::string_view, std::string_view> splitAt(const std::uint8_t* data, std::size_t size,
                                                             std::string_view marker) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t at = all.find(marker);
  if (at == std::string_view::npos) return {all, {}};
  return {all.substr(0, at), all.substr(at + marker.size())};
}

}  // namespace ghostlab::fuzz
