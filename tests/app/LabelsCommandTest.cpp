// `ghostlab labels agree` and `ghostlab labels merge` run as a user would, on small label
// files whose figures are computed by hand (tests/core/LabelAgreementTest.cpp has the
// working), and `--classes` with a bad class file.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "CommandRun.h"
#include "io/LabelFile.h"
#include "io/LabelSidecar.h"

namespace ghostlab {
namespace {

using testing::CommandRun;
using testing::ScratchDir;

// The ids in the files: 0 unknown, 1 static, 2 ghost of robot 0.
// point  0 1 2 3 4 5 6 7 8 9
// A      1 1 1 2 2 0 1 2 1 1
// B      1 1 2 2 2 0 1 1 1 0
// kappa = (0.7 - 0.41) / 0.59; IoU unknown 0.5, static 4/7, ghost 0.5; disputed 2, 7, 9.
struct LabelsCommand : ::testing::Test {
  ScratchDir dir{"labels-cmd"};
  void SetUp() override {
    io::writeLabelValues(dir / "a.label", {1, 1, 1, 2, 2, 0, 1, 2, 1, 1});
    io::writeLabelValues(dir / "b.label", {1, 1, 2, 2, 2, 0, 1, 1, 1, 0});
    io::writeLabelValues(dir / "c.label", {1, 1, 2, 2, 2, 0, 1, 2, 1, 1});
  }
  CommandRun run(const std::string& args) { return testing::runGhostlab(args, dir.path); }
};

TEST_F(LabelsCommand, AgreeJsonHasTheHandComputedFigures) {
  const CommandRun r = run("labels agree " + dir / "a.label" + " " + dir / "b.label" + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["pairs"].size(), 1u);
  const auto& p = j["pairs"][0];
  EXPECT_NEAR(p["kappa"].get<double>(), 0.29 / 0.59, 1e-9);
  EXPECT_EQ(p["agreed"], 7);
  EXPECT_EQ(p["confusion"]["classes"], nlohmann::json({"unknown", "static", "ghost of robot 0"}));
  EXPECT_EQ(p["confusion"]["counts"], nlohmann::json({{1, 0, 0}, {1, 4, 1}, {0, 1, 2}}));
  EXPECT_NEAR(p["iou"][1]["iou"].get<double>(), 4.0 / 7.0, 1e-9);
  EXPECT_EQ(j["disputed"]["count"], 3);
  EXPECT_EQ(j["disputed"]["points"], nlohmann::json({2, 7, 9}));
  EXPECT_FALSE(j.contains("fleiss"));
}

TEST_F(LabelsCommand, AgreeOfThreeHasFleissAndTruth) {
  // C against the truth B: C differs at 7 and 9 only.
  const CommandRun r = run("labels agree " + dir / "a.label" + " " + dir / "b.label" + " " + dir / "c.label" +
                           " --truth " + dir / "b.label" + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["pairs"].size(), 3u);
  ASSERT_TRUE(j.contains("fleiss"));
  EXPECT_EQ(j["labelers"][1]["truth"]["kappa"], 1.0);
  EXPECT_EQ(j["labelers"][2]["truth"]["agreed"], 8);
  EXPECT_EQ(j["disputed"]["points"], nlohmann::json({2, 7, 9}));
}

TEST_F(LabelsCommand, AgreeTextNamesKappaAndTheDisputedPoints) {
  const CommandRun r = run("labels agree " + dir / "a.label" + " " + dir / "b.label");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("Cohen's kappa 0.4915"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("disputed points: 3 (2, 7, 9)"), std::string::npos) << r.out;
}

TEST_F(LabelsCommand, MergeReviewKeepsTheDisputesInTheSidecar) {
  const CommandRun r = run("labels merge " + dir / "a.label" + " " + dir / "b.label" + " -o " + dir / "m.label" +
                           " --policy review --annotator carol");
  ASSERT_EQ(r.code, 0) << r.err;
  // Unknown abstains: point 9 (static, unknown) is agreed static. Disputed: 2 and 7.
  EXPECT_EQ(io::readLabelValues(dir / "m.label"), (std::vector<std::uint32_t>{1, 1, 0, 2, 2, 0, 1, 0, 1, 1}));
  const auto sc = io::readLabelSidecar(dir / "m.label");
  ASSERT_TRUE(sc.has_value());
  EXPECT_EQ(sc->provenance.annotator, "carol");
  ASSERT_TRUE(sc->review.has_value());
  EXPECT_EQ(sc->review->points, (std::vector<std::uint32_t>{2, 7}));
  EXPECT_EQ(sc->review->labels, (std::vector<std::vector<LabelCode>>{{1, 2}, {2, 1}}));
  EXPECT_NE(r.out.find("2 left to review"), std::string::npos) << r.out;
  EXPECT_EQ(sc->review->radius, 0.0f);  // none chosen: the review window's, when it is first opened

  const CommandRun rad = run("labels merge " + dir / "a.label" + " " + dir / "b.label" + " -o " + dir / "r.label" +
                             " --policy review --cluster-radius 0.15");
  ASSERT_EQ(rad.code, 0) << rad.err;
  EXPECT_EQ(io::readLabelSidecar(dir / "r.label")->review->radius, 0.15f);

  const CommandRun aw = run("labels merge " + dir / "a.label" + " " + dir / "b.label" + " -o " + dir / "aw.label" +
                            " --policy a-wins");
  ASSERT_EQ(aw.code, 0) << aw.err;
  EXPECT_EQ(io::readLabelValues(dir / "aw.label"), (std::vector<std::uint32_t>{1, 1, 1, 2, 2, 0, 1, 2, 1, 1}));
  EXPECT_FALSE(io::readLabelSidecar(dir / "aw.label")->review.has_value());
}

TEST_F(LabelsCommand, BadInputIsOneLineAndExitCode2) {
  CommandRun r = run("labels merge " + dir / "a.label" + " " + dir / "b.label" + " -o " + dir / "m.label" +
                     " --policy b-wins");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--policy b-wins: expected majority, a-wins or review"), std::string::npos) << r.err;
  r = run("labels merge " + dir / "a.label" + " " + dir / "b.label" + " -o " + dir / "m.label" + " --cluster-radius 0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--cluster-radius 0.1: only --policy review makes clusters"), std::string::npos) << r.err;
  r = run("labels merge " + dir / "a.label" + " " + dir / "b.label" + " -o " + dir / "m.label" +
          " --policy review --cluster-radius=-1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--cluster-radius -1: expected metres above 0, at most 100"), std::string::npos) << r.err;
  io::writeLabelValues(dir / "short.label", {1, 1});
  r = run("labels agree " + dir / "a.label" + " " + dir / "short.label");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("short.label: 2 labels for a session of 10 points"), std::string::npos) << r.err;
  {
    std::ofstream f(dir / "classes.json");
    f << R"({"classes": [{"name": "unknown", "role": "unknown", "id": 0, "colour": [0,0,0]},
                         {"name": "static", "role": "static", "id": 1, "colour": [1,1,1]},
                         {"name": "ghost", "role": "ghost", "id": 2},
                         {"name": "sensor noise", "id": 300}]})";
  }
  r = run("labels agree " + dir / "a.label" + " " + dir / "b.label" + " --classes " + dir / "classes.json");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("classes.json: class \"sensor noise\" has no colour"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  // The GUI's --classes refuses it the same way, before any window.
  r = run("--classes " + dir / "classes.json" + " --headless");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("class \"sensor noise\" has no colour"), std::string::npos) << r.err;
}

TEST_F(LabelsCommand, AnIdTheClassFileLacksIsNamedAndKept) {
  // 300 is in no class: A's point 0 reads unknown, with a one-line note naming the id.
  io::writeLabelValues(dir / "x.label", {300, 1, 1, 2, 2, 0, 1, 2, 1, 1});
  const CommandRun r = run("labels merge " + dir / "x.label" + " " + dir / "b.label" + " -o " + dir / "m.label" +
                           " --policy a-wins");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("class id 300 (1 point) is in no class of the class file: shown as unknown"), std::string::npos)
      << r.err;
  // Unknown abstains: B's static wins at point 0.
  EXPECT_EQ(io::readLabelValues(dir / "m.label")[0], 1u);
}

}  // namespace
}  // namespace ghostlab
