// The scenario family on the command line: simulate family:SEED, info names the draw,
// eval --family prints the per-kind table, filter with no --filter runs the recommended
// pipeline and prints what the carving chose.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"
#include "tests/app/CommandRun.h"

namespace ghostlab {
namespace {

using testing::runGhostlab;
using testing::ScratchDir;

TEST(FamilyCommands, SimulateAndInfoNameTheDraw) {
  ScratchDir dir("family-sim");
  const auto r = runGhostlab("simulate --scenario family:12 -o " + (dir / "s"), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("family:12: laser team of 4 robots"), std::string::npos) << r.out;
  const Session expected = sim::simulate(sim::drawFamily(12).spec, 12);  // noise seed = family seed
  const auto info = runGhostlab("info sim:family:12 --json", dir.path);
  ASSERT_EQ(info.code, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["points"].get<std::size_t>(), expected.pointCount());
  EXPECT_EQ(j["notes"][0].get<std::string>(), "family:12: laser team of 4 robots");
  const auto list = runGhostlab("simulate --list", dir.path);
  EXPECT_NE(list.out.find("family:SEED"), std::string::npos);
  EXPECT_EQ(runGhostlab("info sim:family:x", dir.path).code, 2);
}

TEST(FamilyCommands, EvalFamilyGivesTheTablePerKind) {
  ScratchDir dir("family-eval");
  const auto r = runGhostlab("eval --family 11-12 --filters body,recommended --json", dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seeds"].size(), 2u);
  ASSERT_TRUE(j["teams"].contains("laser"));
  ASSERT_TRUE(j["teams"].contains("stereo"));
  EXPECT_GT(j["teams"]["laser"]["filters"]["recommended"]["mean_aa"].get<double>(), 98.0);
  EXPECT_FALSE(j["seeds"][1]["choices"].empty());
  const auto noIds = runGhostlab("eval --family 12 --filters body --no-ids --json", dir.path);
  ASSERT_EQ(noIds.code, 0) << noIds.err;
  EXPECT_GE(nlohmann::json::parse(noIds.out)["all"]["track_agreement"]["worst"].get<double>(), 0.99);
  EXPECT_EQ(runGhostlab("eval --family 9-3", dir.path).code, 2);
}

TEST(FamilyCommands, RecommendedPipelineReaches99OnMirrorTeamHallByItsBeacons) {
  // The named scenario furthest from 99: four mirror scanners whose estimates are 0.2-0.5 m
  // off, so the body boxes grown by 3 sigma took the walls of the doorways they pass. Placed
  // at the beacons each frame sights, AA 98.15 -> 99.05 (SA 97.56 -> 99.17).
  ScratchDir dir("mirror-hall");
  {
    std::ofstream f(dir / "no-beacons.json");
    f << R"({"filter": "pipeline", "name": "no beacons", "mode": "union", "stages": [
      {"filter": "body", "beacons": 0},
      {"filter": "pipeline", "name": "carving near", "mode": "intersection", "stages": [
        {"filter": "occupancy", "auto_calibrate": 1}, {"filter": "body", "margin": 0.15, "beacons": 0}]}]})";
  }
  const auto r = runGhostlab("eval sim:mirror-team-hall --filters recommended," + (dir / "no-beacons.json") + " --json",
                             dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double withBeacons = j["filters"][0]["aa"].get<double>(), without = j["filters"][1]["aa"].get<double>();
  EXPECT_GE(withBeacons, 99.0);
  EXPECT_GT(j["filters"][0]["sa"].get<double>(), j["filters"][1]["sa"].get<double>() + 1.0);
  EXPECT_GT(withBeacons, without + 0.5);
}

TEST(FamilyCommands, FilterWithNoFilterRunsTheRecommendedPipeline) {
  ScratchDir dir("family-filter");
  const auto r = runGhostlab("filter sim:family:12 -o " + (dir / "out"), dir.path);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("recommended chose: carving near team-mates: occupancy: voxel"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("single scan planes"), std::string::npos) << r.out;
  const auto help = runGhostlab("filter --help", dir.path);
  EXPECT_NE(help.out.find("auto_calibrate"), std::string::npos);
}

}  // namespace
}  // namespace ghostlab
