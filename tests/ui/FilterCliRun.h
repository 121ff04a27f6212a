#pragma once
// Shared by the tests that check a GUI-tuned parameter file against the command line: a
// scratch directory removed afterwards, and the keep/remove mask `ghostlab filter --params`
// writes for a session (the real binary, run as a process).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/model/Labels.h"
#include "io/LabelFile.h"

namespace ghostlab::ui::clitest {

struct Scratch {
  std::filesystem::path dir;
  explicit Scratch(const std::string& name) {
    dir = std::filesystem::temp_directory_path() /
          ("ghostlab-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(std::random_device{}()));
    std::filesystem::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

/// `ghostlab filter SESSION --params PARAMS -o OUT`, its output in OUT/../cli.log; the mask it wrote.
inline Mask cliMask(const std::string& session, const std::filesystem::path& params, const std::filesystem::path& out) {
  const std::string cmd = std::string(GHOSTLAB_BINARY) + " filter " + session + " --params " + params.string() +
                          " -o " + out.string() + " > " + (out.parent_path() / "cli.log").string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const std::vector<std::uint32_t> v = io::readLabelValues(out / "mask.label");
  return Mask(v.begin(), v.end());
}

}  // namespace ghostlab::ui::clitest
