// Snapshot tests: each line of tests/snapshots/cases.txt runs `ghostlab render` with no
// DISPLAY on every offscreen backend and compares the PNG with its baseline under
// tests/baselines/ (metric: tests/ui/SnapshotCompare.h, documented in tests/baselines/README.md).
// A failing case leaves <name>.<backend>.png and <name>.<backend>.diff.png side by side in
// <build>/snapshot-output/. GHOSTLAB_UPDATE_BASELINES=1 rewrites the baselines from the
// osmesa renders instead of comparing them.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/ui/SnapshotCompare.h"
#include "tests/ui/SnapshotFixtures.h"
#include "ui/render/PngFile.h"

namespace ghostlab::ui::snapshot {
namespace {

namespace fs = std::filesystem;

struct SnapshotCase {
  std::string name, baseline, arguments;
  double threshold = 0;
  bool expectSame = true;
  int line = 0;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

const fs::path& casesFile() {
  static const fs::path f = fs::path(GHOSTLAB_TEST_DATA) / "snapshots" / "cases.txt";
  return f;
}

/// Parses cases.txt; a malformed line becomes a case that fails with the reason.
std::vector<SnapshotCase> loadCases() {
  std::vector<SnapshotCase> cases;
  std::ifstream in(casesFile());
  if (!in) return {{"missing-cases-file", "", "", 0, true, 0}};
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    text = trim(text);
    if (text.empty() || text[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream ss(text);
    for (std::string c; std::getline(ss, c, '|');) cols.push_back(trim(c));
    SnapshotCase c;
    c.line = line;
    if (cols.size() != 5) {
      c.name = "malformed-line-" + std::to_string(line);
      cases.push_back(c);
      continue;
    }
    c.name = cols[0];
    c.baseline = cols[1];
    c.threshold = std::atof(cols[2].c_str());
    c.expectSame = cols[3] == "same";
    if (cols[3] != "same" && cols[3] != "differs") c.baseline.clear();
    c.arguments = cols[4];
    for (std::size_t at; (at = c.arguments.find("@TESTDATA@")) != std::string::npos;)
      c.arguments.replace(at, 10, GHOSTLAB_TEST_DATA);
    cases.push_back(c);
  }
  return cases;
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

fs::path outputDir() {
  // <build>/app/ghostlab -> <build>/snapshot-output
  const fs::path dir = fs::path(GHOSTLAB_BINARY).parent_path().parent_path() / "snapshot-output";
  fs::create_directories(dir);
  return dir;
}

class SnapshotTest : public ::testing::TestWithParam<std::tuple<SnapshotCase, std::string>> {};

TEST_P(SnapshotTest, MatchesBaseline) {
  const auto& [c, backend] = GetParam();
  ASSERT_FALSE(c.arguments.empty()) << casesFile() << ":" << c.line << ": malformed case (5 '|' columns expected)";
  ASSERT_FALSE(c.baseline.empty()) << casesFile() << ":" << c.line << ": expect must be 'same' or 'differs'";
  const fs::path dir = outputDir();
  std::string arguments = c.arguments;
  if (arguments.find("@FIXTURES@") != std::string::npos) {  // clouds PCL writes, made on first use
    const std::string fixtures = snapshotFixtures(dir.parent_path()).string();
    for (std::size_t at; (at = arguments.find("@FIXTURES@")) != std::string::npos;) arguments.replace(at, 10, fixtures);
  }
  const fs::path out = dir / (c.name + "." + backend + ".png");
  const fs::path log = dir / (c.name + "." + backend + ".log");
  const fs::path diffFile = dir / (c.name + "." + backend + ".diff.png");
  fs::remove(out);
  fs::remove(diffFile);
  const std::string cmd = "env -u DISPLAY -u WAYLAND_DISPLAY " + quote(GHOSTLAB_BINARY) + " render " + arguments +
                          " -o " + quote(out.string()) + " --size 320x240 --backend " + backend + " > " +
                          quote(log.string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << cmd << "\nsee " << log;
  const RgbaImage actual = readPng(out);

  const fs::path baselineFile = fs::path(GHOSTLAB_TEST_DATA) / "baselines" / (c.baseline + ".png");
  const char* update = std::getenv("GHOSTLAB_UPDATE_BASELINES");
  if (update && std::string(update) == "1" && c.expectSame && backend == "osmesa") {
    writePng(baselineFile, actual);
    std::printf("updated %s\n", baselineFile.c_str());
    return;
  }
  ASSERT_TRUE(fs::exists(baselineFile)) << baselineFile << " is missing; render " << out
                                        << " and refresh with GHOSTLAB_UPDATE_BASELINES=1 (tests/baselines/README.md)";
  const ImageDifference d = compareImages(actual, readPng(baselineFile));
  const bool same = d.fraction() <= c.threshold;
  if (same != c.expectSame || !same) writePng(diffFile, d.diff.empty() ? actual : d.diff);
  if (c.expectSame) {
    EXPECT_TRUE(same) << c.name << " on " << backend << ": " << d.differing << " of " << d.total
                      << " pixels differ by more than " << kDefaultTolerance << " (fraction " << d.fraction()
                      << " > " << c.threshold << ", max channel difference " << d.maxChannelDifference
                      << ")\n  new image:  " << out << "\n  difference: " << diffFile << "\n  baseline:   "
                      << baselineFile;
  } else {
    EXPECT_FALSE(same) << c.name << " on " << backend << " should differ from " << baselineFile << " but only "
                       << d.differing << " of " << d.total << " pixels do";
  }
}

std::string caseName(const ::testing::TestParamInfo<SnapshotTest::ParamType>& info) {
  std::string n = std::get<0>(info.param).name + "_" + std::get<1>(info.param);
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

INSTANTIATE_TEST_SUITE_P(Cases, SnapshotTest,
                         ::testing::Combine(::testing::ValuesIn(loadCases()), ::testing::Values("osmesa", "egl")),
                         caseName);

}  // namespace
}  // namespace ghostlab::ui::snapshot
