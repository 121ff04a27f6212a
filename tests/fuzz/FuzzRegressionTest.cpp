// Runs every fuzz target (tests/fuzz/targets) in the normal suite:
// - on each input kept under regressions/<target>/: findings that were fixed stay fixed
//   (a finding aborts, so the case fails; under the ASan build a memory error does too);
// - on the seed corpus ghostlab-fuzz-corpus wrote from the simulator: each seed is a
//   well-formed file, so each must read without an error (seeds named bad-* excepted),
//   which also checks that the fuzzers start from inputs that reach past the first check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "tests/fuzz/FuzzSupport.h"

#define GHOSTLAB_FUZZ_TARGET(name) extern "C" int ghostlab_fuzz_##name(const std::uint8_t*, std::size_t);
#include "FuzzTargets.inc"
#undef GHOSTLAB_FUZZ_TARGET

namespace {

namespace fs = std::filesystem;

struct Target {
  const char* name;
  int (*run)(const std::uint8_t*, std::size_t);
};

void PrintTo(const Target& t, std::ostream* os) { *os << t.name; }

const std::vector<Target> kTargets{
#define GHOSTLAB_FUZZ_TARGET(name) {#name, ghostlab_fuzz_##name},
#include "FuzzTargets.inc"
#undef GHOSTLAB_FUZZ_TARGET
};

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.') files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

void runOn(const Target& t, const fs::path& file) {
  std::ifstream f(file, std::ios::binary);
  const std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
  t.run(bytes.data(), bytes.size());
}

class FuzzReplay : public testing::TestWithParam<Target> {};

TEST_P(FuzzReplay, KeptFindingsStayFixed) {
  const Target& t = GetParam();
  for (const fs::path& file : filesIn(fs::path(GHOSTLAB_FUZZ_REGRESSIONS) / t.name)) {
    SCOPED_TRACE(file.string());
    runOn(t, file);
  }
}

TEST_P(FuzzReplay, SeedCorpusReadsWithoutError) {
  const Target& t = GetParam();
  const std::vector<fs::path> seeds = filesIn(fs::path(GHOSTLAB_FUZZ_CORPUS) / t.name);
  ASSERT_FALSE(seeds.empty()) << "no seed corpus for " << t.name << " under " << GHOSTLAB_FUZZ_CORPUS
                              << " (ctest runs ghostlab-fuzz-corpus first: the fuzz-corpus fixture)";
  for (const fs::path& seed : seeds) {
    SCOPED_TRACE(seed.string());
    ghostlab::fuzz::refusalsRethrown() = seed.filename().string().rfind("bad-", 0) != 0;
    try {
      runOn(t, seed);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "the seed is refused: " << e.what();
    }
    ghostlab::fuzz::refusalsRethrown() = false;
  }
}

/// session_manifest -> SessionManifest (GoogleTest names take no underscore).
std::string caseName(const testing::TestParamInfo<Target>& info) {
  std::string n;
  bool up = true;
  for (const char* c = info.param.name; *c; ++c) {
    if (*c == '_') {
      up = true;
      continue;
    }
    n += up ? char(std::toupper(static_cast<unsigned char>(*c))) : *c;
    up = false;
  }
  return n;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzReplay, testing::ValuesIn(kTargets), caseName);

}  // namespace
