// ROS 2 MCAP logs written by the reference implementations (@mcap/core's McapWriter with
// @foxglove/rosmsg2-serialization, in Node) from a simulated team, read by GhostLab's MCAP
// reader: every chunk compression, chunked and not, with a full summary, with chunk and
// message indexes but no statistics, and with no summary at all; messages out of log-time
// order inside chunks; logs cut short. Exact counts, points and poses against what
// @mcap/core's own stream reader finds in the same bytes.
#include <gtest/gtest.h>

#include <cstring>
#include <iostream>

#include "io/ros/RecordedLogSource.h"
#include "io/ros2/McapLog.h"
#include "io/ros2/McapReader.h"
#include "io/ros2/Ros2Log.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;
using ghostlab::test::TempDir;

namespace {

struct McapCase {
  std::string name, options;
  bool indexed;  // opened from the summary's indexes (else scanned)
};

std::ostream& operator<<(std::ostream& o, const McapCase& c) { return o << c.name; }

class McapInterop : public ::testing::TestWithParam<McapCase> {};

TEST_P(McapInterop, ReadsWhatTheReferenceWriterWrote) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  const McapCase& c = GetParam();
  TempDir d;
  const auto file = d / (c.name + ".mcap");
  const nlohmann::json ex = test::writeNodeMcap(file, c.options);
  ASSERT_TRUE(ex.contains("topics"));
  const bool cut = c.options.find("--cut") != std::string::npos;
  // Shuffled logs really are out of log-time order in the file.
  EXPECT_EQ(ex["fileOrderIsLogOrder"].get<bool>(), c.options.find("--shuffle") == std::string::npos);
  if (!cut) {
    // The reference reader saw every message written, and the team's own points.
    EXPECT_EQ(ex["messages"], ex["written"]);
    const auto points = test::pointsByRobot(ex);
    EXPECT_EQ(points, test::team().pointsPerRobot);
  } else {
    EXPECT_LT(ex["messages"].get<std::size_t>(), ex["written"].get<std::size_t>());
    EXPECT_GT(ex["messages"].get<std::size_t>(), 0u);
  }
  const auto log = io::openRos2Log(file);
  ASSERT_NE(dynamic_cast<io::ros2::McapLog*>(log.get()), nullptr);
  test::expectLogMatches(*log, ex);
  io::ros2::McapReader reader(file);
  EXPECT_EQ(reader.indexed(), c.indexed);
  const auto warnings = log->warnings();
  if (cut) {
    ASSERT_EQ(warnings.size(), 1u);
    EXPECT_NE(warnings[0].find("log cut short"), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find(file.string()), std::string::npos) << warnings[0];
    EXPECT_NE(warnings[0].find(std::to_string(ex["messages"].get<std::size_t>()) + " complete messages"), std::string::npos)
        << warnings[0];
  } else {
    EXPECT_TRUE(warnings.empty()) << warnings.front();
  }
  if (!cut) {
    // The import sizes the session once: on each sensor topic, its first message's points
    // times its messages. Each robot has its clouds and one 5-beam LaserScan at t0
    // (team_messages.mjs).
    std::map<std::string, std::size_t> first;
    for (const Frame& fr : test::team().team.frames())
      first.emplace(test::team().team.robots[std::size_t(fr.meta.robot)].name, fr.count);
    std::size_t hint = 0;
    for (const auto& [name, frames] : test::team().framesPerRobot) hint += first.at(name) * frames + 5;
    EXPECT_EQ(io::RecordedLogSource(io::openRos2Log(file)).pointCountHint(), hint);
  }
  std::size_t points = 0;
  for (const auto& [robot, n] : test::pointsByRobot(ex)) points += n;
  // The interop matrix, for the report.
  std::cout << "[interop] @mcap/core " << c.name << " -> " << points << " points, " << ex["messages"] << " of "
            << ex["written"] << " messages\n";
}

INSTANTIATE_TEST_SUITE_P(
    Ros2, McapInterop,
    ::testing::Values(
        McapCase{"zstd_full", "--compression zstd --summary full", true},
        McapCase{"zstd_index", "--compression zstd --summary index", true},
        McapCase{"zstd_nosummary", "--compression zstd --summary none", false},
        McapCase{"lz4_full", "--compression lz4 --summary full", true},
        McapCase{"lz4_index", "--compression lz4 --summary index", true},
        McapCase{"lz4_nosummary", "--compression lz4 --summary none", false},
        McapCase{"none_full", "--compression none --summary full", true},
        McapCase{"none_index", "--compression none --summary index", true},
        McapCase{"none_nosummary", "--compression none --summary none", false},
        McapCase{"unchunked_full", "--unchunked --summary full", false},
        McapCase{"unchunked_nosummary", "--unchunked --summary none", false},
        McapCase{"zstd_full_shuffled", "--compression zstd --summary full --shuffle", true},
        McapCase{"lz4_nosummary_shuffled", "--compression lz4 --summary none --shuffle", false},
        McapCase{"unchunked_shuffled", "--unchunked --summary none --shuffle", false},
        McapCase{"zstd_full_cut", "--compression zstd --summary full --cut 0.6", false},
        McapCase{"none_nosummary_cut", "--compression none --summary none --cut 0.45", false},
        McapCase{"unchunked_cut", "--unchunked --summary full --cut 0.7", false}),
    [](const ::testing::TestParamInfo<McapCase>& i) { return i.param.name; });

}  // namespace
