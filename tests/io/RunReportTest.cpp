// Run-history export: the exact CSV and Markdown text and the JSON values of a known history.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/filters/FrequencyFilter.h"
#include "core/filters/PositionFilter.h"
#include "io/RunReport.h"
#include "TempDir.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace run_report_test {

using namespace ghostlab;

namespace {

FilterEvaluation evalOf(std::size_t ghosts, std::size_t ghostsRemoved, std::size_t others, std::size_t othersRemoved,
                        double planeErr, double planeInl, double seconds, double pps) {
  FilterEvaluation e;
  e.counts.points = ghosts + others;
  e.counts.removed = ghostsRemoved + othersRemoved;
  e.counts.ghosts = ghosts;
  e.counts.ghostsRemoved = ghostsRemoved;
  e.counts.others = others;
  e.counts.othersRemoved = othersRemoved;
  e.planeErrorImprovementPct = planeErr;
  e.planeInlierImprovementPct = planeInl;
  e.seconds = seconds;
  e.pointsPerSecond = pps;
  return e;
}

// Run 1: frequency, 5 of 20 ghosts and 49 of 980 others removed: 25 %, 5 %; SA 95, DA 25,
// AA sqrt(2375) = 48.73, HA 4750 / 120 = 39.58, filtered 54 / 1000 = 5.40 %.
// Run 2: position, 19 of 20 and 98 of 980: 95 %, 10 %; SA 90, DA 95, AA sqrt(8550) = 92.47,
// HA 17100 / 185 = 92.43, filtered 11.70 %.
RunHistory knownHistory() {
  RunHistory h;
  FrequencyFilter f;
  f.params.resolution = 0.25f;
  f.params.k = 1.5f;
  h.add(f, evalOf(20, 5, 980, 49, 12.5, 3.25, 0.0125, 80000));
  PositionFilter p;
  p.params.k = 2.0f;
  p.params.sigma = 0.5f;
  h.add(p, evalOf(20, 19, 980, 98, -2.0, 0.0, 0.5, 2000), "hand");
  return h;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kCsv =
    "run,filter,labels,points,removed,ghosts,ghosts_removed,others,other_removed,ghosts_removed_pct,"
    "other_removed_pct,plane_error_improvement_pct,plane_inlier_improvement_pct,sa,da,aa,ha,filtered_pct,"
    "seconds,points_per_second,params\n"
    "1,frequency,truth,1000,54,20,5,980,49,25.00,5.00,12.50,3.25,95.00,25.00,48.73,39.58,5.40,0.013,80000,"
    "\"{\"\"filter\"\":\"\"frequency\"\",\"\"k\"\":1.5,\"\"resolution\"\":0.25}\"\n"
    "2,position,hand,1000,117,20,19,980,98,95.00,10.00,-2.00,0.00,90.00,95.00,92.47,92.43,11.70,0.500,2000,"
    "\"{\"\"filter\"\":\"\"position\"\",\"\"k\"\":2.0,\"\"sigma\"\":0.5}\"\n";

const char* kMarkdown =
    "# Tuning\n"
    "\n"
    "Session: sim:lap-laser:1. 2 runs.\n"
    "\n"
    "| Run | Filter | Labels | Ghosts removed % | Other removed % | Plane error improvement % | "
    "Plane inlier improvement % | SA | DA | AA | HA | Filtered % | Seconds |\n"
    "|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
    "| 1 | frequency | truth | 25.00 | 5.00 | 12.50 | 3.25 | 95.00 | 25.00 | 48.73 | 39.58 | 5.40 | 0.013 |\n"
    "| 2 | position | hand | 95.00 | 10.00 | -2.00 | 0.00 | 90.00 | 95.00 | 92.47 | 92.43 | 11.70 | 0.500 |\n"
    "\n"
    "Best by AA: run 2 (position), AA 92.47.\n"
    "\n"
    "## Parameters\n"
    "\n"
    "Run 1 (frequency):\n"
    "\n"
    "```json\n"
    "{\n"
    "  \"filter\": \"frequency\",\n"
    "  \"k\": 1.5,\n"
    "  \"resolution\": 0.25\n"
    "}\n"
    "```\n"
    "\n"
    "Run 2 (position):\n"
    "\n"
    "```json\n"
    "{\n"
    "  \"filter\": \"position\",\n"
    "  \"k\": 2.0,\n"
    "  \"sigma\": 0.5\n"
    "}\n"
    "```\n";

}  // namespace

TEST(RunReport, CsvIsOneRowPerRunWithTheParameterJson) { EXPECT_EQ(io::runHistoryCsv(knownHistory()), kCsv); }

TEST(RunReport, MarkdownHasTheComparisonTableBestRunAndParameters) {
  EXPECT_EQ(io::runHistoryMarkdown(knownHistory(), "Tuning", "sim:lap-laser:1"), kMarkdown);
  // An empty history: the table head only, no best run, no parameters.
  EXPECT_EQ(io::runHistoryMarkdown(RunHistory{}, "T", "s"),
            "# T\n\nSession: s. 0 runs.\n\n"
            "| Run | Filter | Labels | Ghosts removed % | Other removed % | Plane error improvement % | "
            "Plane inlier improvement % | SA | DA | AA | HA | Filtered % | Seconds |\n"
            "|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
}

TEST(RunReport, JsonCarriesEvalKeysAndTheParameters) {
  const nlohmann::json j = io::runHistoryJson(knownHistory());
  ASSERT_EQ(j["runs"].size(), 2u);
  const auto& a = j["runs"][0];
  EXPECT_EQ(a["id"], 1);
  EXPECT_EQ(a["name"], "frequency");
  EXPECT_EQ(a["labels"], "truth");
  EXPECT_EQ(a["params"], nlohmann::json::parse(R"({"filter": "frequency", "k": 1.5, "resolution": 0.25})"));
  EXPECT_EQ(a["points"], 1000);
  EXPECT_EQ(a["ghosts_removed"], 5);
  EXPECT_EQ(a["other_removed"], 49);
  EXPECT_DOUBLE_EQ(a["ghosts_removed_pct"].get<double>(), 25.0);
  EXPECT_DOUBLE_EQ(a["other_removed_pct"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(a["filtered_pct"].get<double>(), 5.4);
  EXPECT_DOUBLE_EQ(a["sa"].get<double>(), 95.0);
  EXPECT_DOUBLE_EQ(a["da"].get<double>(), 25.0);
  EXPECT_NEAR(a["aa"].get<double>(), 48.7339717, 1e-6);
  EXPECT_NEAR(a["ha"].get<double>(), 39.5833333, 1e-6);
  EXPECT_DOUBLE_EQ(a["plane_error_improvement_pct"].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(a["plane_inlier_improvement_pct"].get<double>(), 3.25);
  EXPECT_DOUBLE_EQ(a["seconds"].get<double>(), 0.0125);
  EXPECT_DOUBLE_EQ(a["points_per_second"].get<double>(), 80000.0);
  EXPECT_TRUE(a["plane"].contains("before"));
  EXPECT_TRUE(a["plane"].contains("after"));
  EXPECT_EQ(j["runs"][1]["labels"], "hand");
  EXPECT_EQ(j["best_by_aa"], 2);
  EXPECT_TRUE(io::runHistoryJson(RunHistory{})["best_by_aa"].is_null());
}

TEST(RunReport, WritesTheFormatTheExtensionAsksFor) {
  test::TempDir dir;
  const RunHistory h = knownHistory();
  io::writeRunReport(dir / "runs.csv", h, "sim:lap-laser:1");
  EXPECT_EQ(slurp(dir / "runs.csv"), kCsv);
  io::writeRunReport(dir / "runs.md", h, "sim:lap-laser:1");
  EXPECT_EQ(slurp(dir / "runs.md").substr(0, 22), "# GhostLab run report\n");
  io::writeRunReport(dir / "runs.json", h, "sim:lap-laser:1");
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "runs.json")), io::runHistoryJson(h));
  try {
    io::writeRunReport(dir / "runs.txt", h, "s");
    FAIL() << "no error for .txt";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("runs.txt"), std::string::npos) << e.what();
  }
}

}  // namespace run_report_test
