// The headless subcommands end to end, run as processes: simulate, info, filter, eval,
// render, with their outputs checked against the same work done in-process.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>

#include "core/sim/TeamSimulator.h"
#include "io/LabelFile.h"
#include "io/ScenarioReader.h"
#include "tests/app/CommandRun.h"

namespace ghostlab {
namespace {

namespace fs = std::filesystem;
using testing::runGhostlab;
using testing::ScratchDir;

TEST(SimulateCommand, WritesTheSessionTheSimulatorMakes) {
  ScratchDir dir("simulate");
  const auto r = runGhostlab("simulate --scenario lap-laser --seed 3 -o " + (dir / "s"), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const Session expected = sim::simulate(io::loadScenario("lap-laser"), 3);

  const auto info = runGhostlab("info " + (dir / "s") + " --json", dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["points"].get<std::size_t>(), expected.pointCount());
  EXPECT_EQ(j["ghost_points"].get<std::size_t>(), expected.truth().countGhosts());
  EXPECT_EQ(j["frames"].get<std::size_t>(), expected.frames().size());
  EXPECT_EQ(j["robots"].size(), expected.robots.size());
}

TEST(SimulateCommand, SameSeedSameBytesOtherSeedOtherCloud) {
  ScratchDir dir("simulate-seed");
  ASSERT_EQ(runGhostlab("simulate --scenario lap-laser --seed 5 -o " + (dir / "a"), dir.path).code, 0);
  ASSERT_EQ(runGhostlab("simulate --scenario lap-laser --seed 5 -o " + (dir / "b"), dir.path).code, 0);
  ASSERT_EQ(runGhostlab("simulate --scenario lap-laser --seed 6 -o " + (dir / "c"), dir.path).code, 0);
  EXPECT_EQ(testing::slurp(dir.path / "a/manifest.json"), testing::slurp(dir.path / "b/manifest.json"));
  EXPECT_EQ(testing::slurp(dir.path / "a/frames/000010.pcd"), testing::slurp(dir.path / "b/frames/000010.pcd"));
  EXPECT_NE(testing::slurp(dir.path / "a/frames/000010.pcd"), testing::slurp(dir.path / "c/frames/000010.pcd"));
}

TEST(SimulateCommand, KthLayoutKeepsPointsAndGhosts) {
  ScratchDir dir("simulate-kth");
  ASSERT_EQ(runGhostlab("simulate --scenario lap-laser --seed 2 --format kth -o " + (dir / "k"), dir.path).code, 0);
  EXPECT_TRUE(fs::exists(dir.path / "k/gt_cloud.pcd"));
  const auto info = runGhostlab("info " + (dir / "k") + " --json", dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  const Session expected = sim::simulate(io::loadScenario("lap-laser"), 2);
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["points"].get<std::size_t>(), expected.pointCount());
  EXPECT_EQ(j["ghost_points"].get<std::size_t>(), expected.truth().countGhosts());
}

TEST(SimulateCommand, BadInputNamesTheProblemAndWritesNothing) {
  ScratchDir dir("simulate-bad");
  auto r = runGhostlab("simulate --scenario no-such-team -o " + (dir / "x"), dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no-such-team"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("lap-laser"), std::string::npos) << "the message lists the known scenarios: " << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "x"));

  r = runGhostlab("simulate --scenario lap-laser", dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
}

TEST(FilterCommand, WritesAMaskForEveryPointAndTheKeptCloud) {
  ScratchDir dir("filter");
  const auto r = runGhostlab("filter sim:lap-laser:1 --filter body -o " + (dir / "out"), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const Session s = sim::simulate(io::loadScenario("lap-laser"), 1);
  const auto mask = io::readLabelValues(dir.path / "out/mask.label");
  ASSERT_EQ(mask.size(), s.pointCount());
  std::size_t kept = 0, ghostsKept = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    kept += mask[i] != 0;
    ghostsKept += mask[i] != 0 && label::isGhost(s.truth().codes[i]);
  }
  EXPECT_GT(kept, s.pointCount() * 98 / 100);
  EXPECT_LT(ghostsKept, s.truth().countGhosts() / 100 + 1);
  EXPECT_TRUE(fs::exists(dir.path / "out/kept.pcd"));
  const auto info = runGhostlab("info " + (dir / "out/kept.pcd") + " --json", dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["points"].get<std::size_t>(), kept);
}

TEST(EvalCommand, JsonCarriesEveryFilterWithItsMetrics) {
  ScratchDir dir("eval");
  const auto r = runGhostlab("eval sim:lap-laser:1 --filters body,frequency --json", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["filters"].size(), 2u);
  for (const auto& f : j["filters"]) {
    for (const char* key : {"name", "ghosts_removed_pct", "other_removed_pct", "sa", "da", "aa", "seconds",
                            "points_per_second", "plane"})
      EXPECT_TRUE(f.contains(key)) << key;
    EXPECT_TRUE(f["plane"].contains("before"));
    EXPECT_TRUE(f["plane"].contains("after"));
  }
  const auto& body = j["filters"][0];
  EXPECT_EQ(body["name"], "body");
  // The robot-body filter meets the issue's accuracy target on the laser team.
  EXPECT_GE(body["da"].get<double>(), 99.0);
  EXPECT_GE(body["sa"].get<double>(), 99.0);
}

TEST(EvalCommand, UnknownFilterAndBadParamsAreRefused) {
  ScratchDir dir("eval-bad");
  auto r = runGhostlab("eval sim:lap-laser:1 --filters nonsense", dir.path);
  EXPECT_EQ(r.code, 2);  // bad input, as the README says
  EXPECT_NE(r.err.find("nonsense"), std::string::npos) << r.err;

  { std::ofstream(dir.path / "p.json") << R"({"filter": "frequency", "k": "three"})"; }
  r = runGhostlab("filter sim:lap-laser:1 --params " + (dir / "p.json") + " -o " + (dir / "o"), dir.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("k"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path / "o/mask.label"));
  // A path that is not there: the same code, from every command that reads a session.
  for (const std::string& cmd : {"filter " + (dir / "none") + " --filter body -o " + (dir / "o"), "eval " + (dir / "none")}) {
    r = runGhostlab(cmd, dir.path);
    EXPECT_EQ(r.code, 2) << cmd;
    EXPECT_NE(r.err.find("none"), std::string::npos) << r.err;
  }
}

// The machine-readable form of `bench`: each row with its seconds (in seconds: a 64-vertex
// lasso's rasterisation, a row timed in microseconds, is far from a second, whatever the
// machine) and its counters. Speed itself is not checked here.
#ifdef GHOSTLAB_HAS_BENCH
constexpr bool kHasBench = true;
#else
constexpr bool kHasBench = false;  // GHOSTLAB_BUILD_BENCH=OFF (the asan and tsan presets)
#endif

TEST(BenchCommand, JsonCarriesEachRowInSecondsWithItsCounters) {
  if (!kHasBench) GTEST_SKIP() << "built without the benchmarks (GHOSTLAB_BUILD_BENCH=OFF)";
  ScratchDir dir("bench");
  const auto r = runGhostlab("bench --ui --json --min-time 0.01 --filter '^ui/select_lasso_rasterise'", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["benchmarks"].size(), 1u) << r.out;
  const auto& row = j["benchmarks"][0];
  EXPECT_EQ(row["name"], "ui/select_lasso_rasterise_64_vertices/ghostlab");
  EXPECT_GT(row["seconds"].get<double>(), 0.0);
  EXPECT_LT(row["seconds"].get<double>(), 1.0);
  EXPECT_TRUE(row["counters"].is_object());
  EXPECT_TRUE(j["ratios"].is_array());
}

// `bench` hands every argument to ghostlab-bench beside the tool, --help included.
TEST(BenchCommand, HandsItsArgumentsToTheBenchmarkProgram) {
  if (!kHasBench) GTEST_SKIP() << "built without the benchmarks (GHOSTLAB_BUILD_BENCH=OFF)";
  ScratchDir dir("bench-help");
  const auto r = runGhostlab("bench --help", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Usage: ghostlab bench"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--min-time"), std::string::npos) << r.out;
  const auto bad = runGhostlab("bench --no-such-option", dir.path);
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.err.find("--no-such-option"), std::string::npos) << bad.err;
}

/// Runs the shell command line `command` with stdout/stderr to files in `dir`: its exit
/// code and stderr.
std::pair<int, std::string> runProgram(const std::string& command, const ScratchDir& dir) {
  const std::string cmd = command + " >'" + (dir / "out.txt") + "' 2>'" + (dir / "err.txt") + "'";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, testing::slurp(dir.path / "err.txt")};
}

/// What `ldd` lists for `program`.
std::string librariesOf(const std::filesystem::path& program, const ScratchDir& dir) {
  const std::string cmd = "ldd '" + program.string() + "' >'" + (dir / "ldd.txt") + "'";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return testing::slurp(dir.path / "ldd.txt");
}

const std::filesystem::path kMain = std::filesystem::path(GHOSTLAB_BINARY).parent_path() / "ghostlab-main";

// A tool copied without ghostlab-bench beside it says what to build (exit 2).
TEST(BenchCommand, WithoutTheBenchmarkProgramBesideItSaysWhatToBuild) {
  ScratchDir dir("bench-alone");
  std::filesystem::copy_file(GHOSTLAB_BINARY, dir.path / "ghostlab");
  std::filesystem::copy_file(kMain, dir.path / "ghostlab-main");
  const auto [code, err] = runProgram("'" + (dir / "ghostlab") + "' bench", dir);
  EXPECT_EQ(code, 2);
  if (kHasBench) {
    EXPECT_NE(err.find((dir.path / "ghostlab-bench").string()), std::string::npos) << err;
    EXPECT_NE(err.find("--target ghostlab_bench"), std::string::npos) << err;
  } else {  // a build configured without them says so, and how it was configured
    EXPECT_NE(err.find("this build has no benchmarks (configured with -DGHOSTLAB_BUILD_BENCH=OFF)"), std::string::npos)
        << err;
  }
}

// The benchmark peers and Google Benchmark are not libraries of the tool itself: together
// they were about 130 ms of dynamic linking at every start and 35 MB resident
// (app/CMakeLists.txt).
TEST(BenchCommand, TheToolLoadsNoneOfThePeersLibraries) {
  ScratchDir dir("bench-ldd");
  const std::string libs = librariesOf(kMain, dir);
  ASSERT_NE(libs.find("libc.so"), std::string::npos) << libs;  // (the check reads the right list)
  for (const char* peer : {"libbenchmark", "libpcl_segmentation", "libpcl_filters", "libpcl_features", "liboctomap"})
    EXPECT_EQ(libs.find(peer), std::string::npos) << peer;
}

// `ghostlab` is a launcher: it needs only the C and C++ runtimes (so that the tool starts
// once, not twice: app/launcher/Launcher.cpp) and runs the real tool.
TEST(Launcher, LoadsOnlyTheRuntimesAndRunsTheTool) {
  ScratchDir dir("launcher");
  const std::string libs = librariesOf(GHOSTLAB_BINARY, dir);
  ASSERT_NE(libs.find("libc.so"), std::string::npos) << libs;
  for (const char* heavy : {"libvtk", "libpcl", "libLLVM", "libros", "libtbb", "libGL"})
    EXPECT_EQ(libs.find(heavy), std::string::npos) << heavy << " in\n" << libs;
  const auto version = runGhostlab("--version", dir.path);
  EXPECT_EQ(version.code, 0) << version.err;
  EXPECT_NE(version.out.find("ghostlab 0.1.0"), std::string::npos) << version.out;
  const auto bad = runGhostlab("info /no/such/session", dir.path);
  EXPECT_EQ(bad.code, 2) << bad.err;
  EXPECT_NE(bad.err.find("/no/such/session"), std::string::npos) << bad.err;
}

// What the launcher hands on, seen by a stand-in for ghostlab-main (a shell script): the
// arguments as given, malloc's tunables added to the caller's, and the exit code back.
TEST(Launcher, HandsOnArgumentsTunablesAndExitCode) {
  ScratchDir dir("launcher-args");
  std::filesystem::copy_file(GHOSTLAB_BINARY, dir.path / "ghostlab");
  {
    std::ofstream stand(dir.path / "ghostlab-main");
    stand << "#!/bin/sh\nprintf '%s|' \"$0\" \"$@\" >&2\nprintf '%s' \"$GLIBC_TUNABLES\" >&2\nexit 7\n";
  }
  std::filesystem::permissions(dir.path / "ghostlab-main", std::filesystem::perms::owner_all);
  const auto [code, err] = runProgram("env GLIBC_TUNABLES=glibc.malloc.check=0 '" + (dir / "ghostlab") + "' render 'a b' --ui", dir);
  EXPECT_EQ(code, 7);
  EXPECT_EQ(err, (dir / "ghostlab-main") + "|render|a b|--ui|"
                 "glibc.malloc.check=0:glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432");
}

// A launcher copied without ghostlab-main beside it names what it looked for.
TEST(Launcher, WithoutTheMainProgramBesideItSaysWhatItLookedFor) {
  ScratchDir dir("launcher-alone");
  std::filesystem::copy_file(GHOSTLAB_BINARY, dir.path / "ghostlab");
  const auto [code, err] = runProgram("'" + (dir / "ghostlab") + "' --version", dir);
  EXPECT_EQ(code, 1);
  EXPECT_NE(err.find((dir.path / "ghostlab-main").string() + ": No such file or directory"), std::string::npos) << err;
}

TEST(DefaultCommand, AMistypedCommandIsNamedAsSuchWithTheCommands) {
  ScratchDir d("mistyped");
  const testing::CommandRun r = runGhostlab("simulte", d.path);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'simulte' is neither a file nor a command"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("simulate"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("no such file"), std::string::npos) << r.err;
  // The same with arguments after it (CLI11 would say "arguments were not expected").
  const testing::CommandRun a = runGhostlab("evaluate run1 --json", d.path);
  EXPECT_EQ(a.code, 2);
  EXPECT_NE(a.err.find("'evaluate' is neither a file nor a command"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("eval"), std::string::npos) << a.err;
  EXPECT_EQ(a.err.find("not expected"), std::string::npos) << a.err;
  // A real command's own parse errors stay its own.
  const testing::CommandRun c = runGhostlab("render a b c", d.path);
  EXPECT_NE(c.code, 0);
  EXPECT_EQ(c.err.find("neither a file nor a command"), std::string::npos) << c.err;
  // A path that is no file is still reported as one.
  const testing::CommandRun p = runGhostlab("'" + (d.path / "cloud.pcd").string() + "'", d.path);
  EXPECT_EQ(p.code, 2);
  EXPECT_NE(p.err.find("no such file or directory"), std::string::npos) << p.err;
}

}  // namespace
}  // namespace ghostlab
