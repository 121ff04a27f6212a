// `ghostlab info` run as a process on hand-built sessions and on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "core/model/Session.h"
#include "io/SessionWriter.h"
#include "tests/app/CommandRun.h"

namespace ghostlab {
namespace {

namespace fs = std::filesystem;

using testing::CommandRun;
CommandRun run(const std::string& args, const fs::path& scratch) { return testing::runGhostlab(args, scratch); }

class InfoCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("ghostlab-info-" + std::to_string(std::random_device{}()));
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  /// Two robots; robot 0: 2 frames of 4 points (1 ghost each), robot 1: 1 frame of 3
  /// points (none), with 5 dropped invalid points; true poses 0.5 m from the odometry.
  void writeSession(const fs::path& where, bool truth) {
    Session s;
    s.name = "tiny";
    s.robots.resize(2);
    s.robots[0].name = "alpha";
    s.robots[0].sensor = SensorKind::DownLaser;
    s.robots[1].id = 1;
    s.robots[1].name = "bravo";
    s.robots[1].sensor = SensorKind::Stereo;
    auto add = [&](int robot, double t, std::size_t n, std::size_t ghosts, std::size_t dropped) {
      FrameData d;
      d.meta.robot = robot;
      d.meta.stamp = t;
      d.meta.odometry = Pose2{t, 0, 0};
      if (truth) d.meta.truth = Pose2{t, 0.5, 0};
      d.meta.droppedInvalid = dropped;
      for (std::size_t i = 0; i < n; ++i) {
        d.points.xyz.insert(d.points.xyz.end(), {float(i), 1.0f, 0.5f});
        if (truth) d.truth.push_back(i < ghosts ? label::ghostOf(1 - robot) : label::kStatic);
      }
      s.append(std::move(d), PoseSource::Filter);
    };
    add(0, 0.0, 4, 1, 0);
    add(1, 0.0, 3, 0, 5);
    add(0, 1.0, 4, 1, 0);
    io::writeSession(s, where);
  }
  fs::path dir;
};

TEST_F(InfoCommand, JsonReportsCountsAndPoseError) {
  writeSession(dir / "s", true);
  const CommandRun r = run("info '" + (dir / "s").string() + "' --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 3);
  EXPECT_EQ(j["points"], 11);
  EXPECT_EQ(j["ghost_points"], 2);
  EXPECT_EQ(j["static_points"], 9);
  EXPECT_EQ(j["dropped_invalid"], 5);
  ASSERT_EQ(j["robots"].size(), 2u);
  EXPECT_EQ(j["robots"][0]["name"], "alpha");
  EXPECT_EQ(j["robots"][0]["sensor"], "down-laser");
  EXPECT_EQ(j["robots"][0]["frames"], 2);
  EXPECT_EQ(j["robots"][0]["points"], 8);
  EXPECT_EQ(j["robots"][0]["ghost_points"], 2);
  EXPECT_EQ(j["robots"][1]["points"], 3);
  EXPECT_EQ(j["robots"][1]["dropped_invalid"], 5);
  // Odometry is exact along x and 0.5 m off the truth in y on every frame.
  EXPECT_NEAR(j["pose_error"]["odometry"]["mean_position_m"].get<double>(), 0.5, 1e-12);
  EXPECT_NEAR(j["pose_error"]["odometry"]["rms_position_m"].get<double>(), 0.5, 1e-12);
  EXPECT_EQ(j["pose_error"]["odometry"]["frames"], 3);
  EXPECT_FLOAT_EQ(j["bounds"]["max"][0].get<float>(), 4.0f);  // x = 3 + t = 1 on the last frame
}

TEST_F(InfoCommand, WithoutTruthGhostsAreNull) {
  writeSession(dir / "s", false);
  const CommandRun r = run("info '" + (dir / "s").string() + "' --json", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["points"], 11);
  EXPECT_TRUE(j["ghost_points"].is_null());
  EXPECT_TRUE(j["pose_error"].is_null());
}

TEST_F(InfoCommand, TextTableListsRobots) {
  writeSession(dir / "s", true);
  const CommandRun r = run("info '" + (dir / "s").string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("alpha"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ghost points    2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dropped invalid 5"), std::string::npos) << r.out;
}

TEST_F(InfoCommand, BadInputIsOneLineAndExitCode2) {
  fs::create_directory(dir / "nosession");
  std::ofstream(dir / "trunc.pcd") << "VERSION .7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 10\nPOINTS 10\nDATA binary\n1234";
  for (const fs::path& p : {dir / "missing", dir / "nosession", dir / "trunc.pcd"}) {
    const CommandRun r = run("info '" + p.string() + "'", dir);
    EXPECT_EQ(r.code, 2) << p;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind("ghostlab: " + p.string() + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace ghostlab
