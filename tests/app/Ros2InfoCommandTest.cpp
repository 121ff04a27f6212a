// `ghostlab info` on ROS 2 logs written by the reference implementations from a simulated
// team (a lone MCAP by @mcap/core, a rosbag2 SQLite folder by Python's sqlite3): every
// robot's frames and points, and a log cut short says how much was cut.
#include <gtest/gtest.h>

#include "CommandRun.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;

namespace {

nlohmann::json infoJson(const std::string& path, const std::filesystem::path& scratch) {
  const auto r = ghostlab::testing::runGhostlab("info " + path + " --json", scratch);
  EXPECT_EQ(r.code, 0) << r.err;
  try {
    return nlohmann::json::parse(r.out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "info printed no JSON: " << r.out << r.err;
    return nlohmann::json::object();
  }
}

std::map<std::string, std::pair<std::size_t, std::size_t>> framesAndPoints(const nlohmann::json& info) {
  std::map<std::string, std::pair<std::size_t, std::size_t>> out;
  for (const auto& r : info["robots"]) out[r["name"]] = {r["frames"].get<std::size_t>(), r["points"].get<std::size_t>()};
  return out;
}

std::map<std::string, std::pair<std::size_t, std::size_t>> teamFramesAndPoints() {
  std::map<std::string, std::pair<std::size_t, std::size_t>> out;
  for (const auto& [name, frames] : test::team().framesPerRobot) out[name] = {frames, test::team().pointsPerRobot.at(name)};
  return out;
}

TEST(InfoCommandRos2, McapOfASimulatedTeam) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  ghostlab::testing::ScratchDir d("info-mcap");
  test::writeNodeMcap(d.path / "team.mcap", "--plain --compression zstd --summary full");
  const nlohmann::json info = infoJson(d / "team.mcap", d.path);
  EXPECT_EQ(framesAndPoints(info), teamFramesAndPoints());
  EXPECT_EQ(info["points"].get<std::size_t>(), test::team().team.pointCount());
}

TEST(InfoCommandRos2, Rosbag2SqliteFolder) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  ghostlab::testing::ScratchDir d("info-db3");
  test::writeNodeMcap(d.path / "team.mcap", "--plain --jsonl " + (d / "team.jsonl"));
  test::writePythonRosbag2((d / "team.jsonl") + " " + (d / "bag") + " --files 2");
  EXPECT_EQ(framesAndPoints(infoJson(d / "bag", d.path)), teamFramesAndPoints());
}

TEST(InfoCommandRos2, LogCutShortSaysHowMuch) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  ghostlab::testing::ScratchDir d("info-cut");
  const nlohmann::json ex = test::writeNodeMcap(d.path / "cut.mcap", "--plain --compression lz4 --summary full --cut 0.5");
  const nlohmann::json info = infoJson(d / "cut.mcap", d.path);
  std::size_t points = 0;
  for (const auto& [robot, n] : test::pointsByRobot(ex)) points += n;
  EXPECT_EQ(info["points"].get<std::size_t>(), points);
  EXPECT_LT(points, test::team().team.pointCount());
  bool said = false;
  for (const auto& n : info["notes"])
    if (n.get<std::string>().find("log cut short") != std::string::npos) said = true;
  EXPECT_TRUE(said) << info["notes"];
  // The human-readable report says it too.
  const auto r = ghostlab::testing::runGhostlab("info " + (d / "cut.mcap"), d.path);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE((r.out + r.err).find("log cut short"), std::string::npos) << r.out << r.err;
}

}  // namespace
