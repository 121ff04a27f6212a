// `ghostlab export --format mcap|rosbag2` as a user runs it, the result read by the
// reference implementations (tests/node/read_mcap.mjs: @mcap/core + rosmsg2-serialization):
// every robot's points and frames of the simulated team it was given.
#include <gtest/gtest.h>

#include "CommandRun.h"
#include "io/ros/RobotNamespaces.h"
#include "io/ros2/Ros2LogWriter.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;

namespace {

nlohmann::json readWithNode(const std::string& file) {
  std::string out;
  EXPECT_EQ(test::runCommand("cd " + test::nodeFolder() + " && node read_mcap.mjs " + file + " 2>&1", &out), 0) << out;
  try {
    return nlohmann::json::parse(out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "read_mcap.mjs printed no JSON: " << out;
    return nlohmann::json::object();
  }
}

void expectTeam(const nlohmann::json& j) {
  const Session& team = test::team().team;  // fig8-laser, seed 1: what sim:fig8-laser:1 simulates
  const std::vector<std::string> ns = io::robotNamespaces(team);
  for (std::size_t r = 0; r < team.robots.size(); ++r) {
    const std::string& name = team.robots[r].name;
    EXPECT_EQ(j["topics"]["/" + ns[r] + "/points"]["points"].get<std::size_t>(), test::team().pointsPerRobot.at(name)) << name;
    EXPECT_EQ(j["topics"]["/" + ns[r] + "/points"]["count"].get<std::size_t>(), test::team().framesPerRobot.at(name)) << name;
  }
  EXPECT_EQ(j["streamed"], j["messages"]);
}

TEST(ExportCommand, McapOfASimulatedTeam) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  ghostlab::testing::ScratchDir d("export-mcap");
  const auto r = ghostlab::testing::runGhostlab("export sim:fig8-laser:1 --format mcap -o " + (d / "team.mcap"), d.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("(mcap)"), std::string::npos) << r.out;
  expectTeam(readWithNode(d / "team.mcap"));
}

TEST(ExportCommand, Rosbag2FolderOfASimulatedTeam) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  ghostlab::testing::ScratchDir d("export-rosbag2");
  const auto r = ghostlab::testing::runGhostlab("export sim:fig8-laser:1 --format rosbag2 -o " + (d / "team"), d.path);
  ASSERT_EQ(r.code, 0) << r.err;
  ASSERT_TRUE(std::filesystem::exists(d.path / "team" / "metadata.yaml"));
  expectTeam(readWithNode(d / "team/team_0.mcap"));
}

}  // namespace

namespace {

TEST(ExportCommand, McapRoundTripKeepsTheTeam) {
  // GhostLab's MCAP read back by GhostLab: robots, frames, points, ghosts and bounds as the
  // simulated team had them (the team message carries names, sensors and bodies).
  ghostlab::testing::ScratchDir d("export-roundtrip");
  ASSERT_EQ(ghostlab::testing::runGhostlab("export sim:fig8-laser:1 --format rosbag2 -o " + (d / "bag"), d.path).code, 0);
  const auto a = ghostlab::testing::runGhostlab("info sim:fig8-laser:1 --json", d.path);
  const auto b = ghostlab::testing::runGhostlab("info " + (d / "bag") + " --json", d.path);
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (const char* key : {"frames", "points", "ghost_points", "static_points", "bounds"}) EXPECT_EQ(ja[key], jb[key]) << key;
  ASSERT_EQ(ja["robots"].size(), jb["robots"].size());
  for (std::size_t r = 0; r < ja["robots"].size(); ++r)
    for (const char* key : {"name", "sensor", "frames", "points", "ghost_points"})
      EXPECT_EQ(ja["robots"][r][key], jb["robots"][r][key]) << key;
}

}  // namespace
