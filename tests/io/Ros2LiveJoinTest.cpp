// Joining a ROS 2 team that is already running (the twin of RosLiveJoinTest): the team as
// real robots record it (no GhostLab topic) is written as an MCAP by the reference writer
// (tests/node/write_team_mcap.mjs --as-robots: @mcap/core, @foxglove/rosmsg2-serialization)
// and published by a real Foxglove WebSocket server (tests/node/foxglove_team_server.mjs:
// @foxglove/ws-protocol, what foxglove_bridge speaks) from t0 = 0, 25 % and 50 % of the log at
// speeds 1 and 4, its transient-local topics (tf_static, the URDFs) handed to the late
// subscriber first, as foxglove_bridge does. The session `ghostlab live --url` fuses must
// equal the MCAP read offline from t0 (RecordedLogOptions::startOffset): the same frames and
// points, sensor poses within 1 mm and 0.05 degrees, and the position, body and occupancy
// masks equal. Two teams: LaserScan robots with only a URDF and a localization estimate;
// PointCloud2 robots with only tf_static and odometry.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

#include "core/filters/FilterRegistry.h"
#include "io/FrameSource.h"
#include "io/SessionSource.h"
#include "io/ros/RecordedLogSource.h"
#include "io/ros2/Ros2Log.h"
#include "tests/io/JoinedSessionCheck.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;
using namespace ghostlab::io;
using ghostlab::test::ChildProcess;
using ghostlab::test::TempDir;

namespace {

struct JoinCase {
  double fraction, speed;
  int latchedAfter = 0;  // the latched messages come after this many others (0: first)
};


std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

void joinAtEveryOffsetAndSpeed(const std::string& teamArgs, const std::string& sensorTopicLeaf) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  GHOSTLAB_REQUIRE_APP();
  TempDir dir;
  sim::ScenarioSpec spec = loadScenario("lap-laser");
  spec.maxFramesPerRobot = 30;
  const Session team = sim::simulate(spec, 1);
  const std::string session = (dir / "team").string();
  writeSession(team, session);
  const std::string mcap = (dir / "team.mcap").string();
  std::string out;
  ASSERT_EQ(test::runCommand("cd " + test::nodeFolder() + " && node write_team_mcap.mjs " + session + " " + mcap +
                                 " --as-robots " + teamArgs,
                             &out),
            0)
      << out;
  const double duration = team.endTime() - team.startTime();  // the statics come with the first frames

  // The last case: tf_static and the URDFs reach us after the first 64 other messages (8
  // instants of the scan team, about 0.45 s at speed 4: longer than the reorder window), as
  // foxglove_bridge may hand a transient-local topic to a late subscriber after the first
  // clouds; the robots must wait for them to join, not join without their mounts.
  for (const JoinCase c : {JoinCase{0, 1}, JoinCase{0.25, 1}, JoinCase{0.5, 1}, JoinCase{0, 4}, JoinCase{0.25, 4},
                           JoinCase{0.5, 4}, JoinCase{0.25, 4, 64}}) {
    const double t0 = c.fraction * duration;
    const std::string name = "t0-" + std::to_string(int(100 * c.fraction)) + "-x" + std::to_string(int(c.speed)) +
                             (c.latchedAfter ? "-latched-late" : "");
    SCOPED_TRACE(name);
    RecordedLogOptions opt;
    opt.startOffset = t0;
    RecordedLogSource offlineSource(openRos2Log(mcap), opt);
    Session offline = readAll(offlineSource);
    ASSERT_GT(offline.frames().size(), 10u);
    const auto fromT0 = std::count_if(team.frames().begin(), team.frames().end(),
                                      [&](const Frame& f) { return f.meta.stamp >= team.startTime() + t0; });
    ASSERT_EQ(offline.frames().size(), std::size_t(fromT0));  // the simulated team's frames from t0

    const int port = test::freeLoopbackPort();
    char start[32];
    std::snprintf(start, sizeof start, "%.9f", t0);
    std::vector<std::string> serverArgv{"node",   test::nodeFolder() + "/foxglove_team_server.mjs",
                                        session,  "--port",
                                        std::to_string(port), "--speed",
                                        std::to_string(c.speed), "--start",
                                        start,    "--as-robots"};
    for (const std::string& w : words(teamArgs)) serverArgv.push_back(w);
    if (c.latchedAfter) {
      serverArgv.push_back("--latched-after");
      serverArgv.push_back(std::to_string(c.latchedAfter));
    }
    const std::string serverLog = (dir / ("server-" + name + ".log")).string();
    ChildProcess server(serverArgv, {}, serverLog);
    for (int i = 0; i < 400 && !test::loopbackPortOpen(port); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
    ASSERT_TRUE(test::loopbackPortOpen(port)) << test::readText(serverLog);

    const auto rec = dir / ("rec-" + name);
    const std::string liveLog = (dir / ("live-" + name + ".log")).string();
    ChildProcess live({GHOSTLAB_BINARY, "live", "--url", "ws://127.0.0.1:" + std::to_string(port), "--record", rec.string(),
                       "--expect-frames", std::to_string(offline.frames().size()), "--duration",
                       std::to_string(int(duration / c.speed + 20)), "--json"},
                      {}, liveLog);
    ASSERT_EQ(live.wait(std::chrono::seconds(60)), 0) << test::readText(liveLog) << "\nserver: " << test::readText(serverLog);
    test::expectJoinedEqualsOffline(loadSession(rec.string()), offline, "ros2 " + sensorTopicLeaf + " " + name);
  }
}

}  // namespace

TEST(Ros2LiveJoin, LaserScanRobotsWithAUrdfJoinedAtAnyOffsetMatchTheLogReadOffline) {
  joinAtEveryOffsetAndSpeed("--laserscan all --urdf --no-tf-static", "scan");
}

TEST(Ros2LiveJoin, CloudRobotsOnOdometryJoinedAtAnyOffsetMatchTheLogReadOffline) {
  joinAtEveryOffsetAndSpeed("--no-amcl", "points");
}
