// `ghostlab live --filter NAME --record DIR` through a real master: a simulated laser team
// (with its ghost labels) exported as a bag and played with `rosbag play`; the continuous
// filter's recorded mask must equal one run of the filter on the recorded session, for an
// incremental filter (position) and a throttled whole-cloud one (frequency), and the JSON
// report must carry its per-robot kept/removed and ghost counts.
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>

#include <nlohmann/json.hpp>

#include "core/filters/FilterRegistry.h"
#include "core/sim/TeamSimulator.h"
#include "io/LabelFile.h"
#include "io/ScenarioReader.h"
#include "io/SessionSource.h"
#include "io/ros/RosBagWriter.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

using namespace ghostlab;
using ghostlab::test::ChildProcess;
using ghostlab::test::TempDir;

TEST(RosLiveFilterCommand, RecordedMaskEqualsOneRunOnTheRecordedSession) {
  GHOSTLAB_REQUIRE_APP();
  if (!test::toolExists("rosmaster") || !test::toolExists("rosbag")) GTEST_SKIP() << "rosmaster/rosbag not installed";
  TempDir dir;
  sim::ScenarioSpec spec = io::loadScenario("lap-laser");
  spec.maxFramesPerRobot = 8;
  const Session team = sim::simulate(spec, 1);
  ASSERT_TRUE(team.hasTruth());
  const std::string bag = (dir / "team.bag").string();
  io::writeRosBag(team, bag);

  const int port = test::freeLoopbackPort();
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  const std::vector<std::string> env{"ROS_MASTER_URI=" + uri, "ROS_IP=127.0.0.1",
                                     "ROS_HOME=" + (dir / "roshome").string(), "PYTHONUNBUFFERED=1"};
  ChildProcess master({"rosmaster", "--core", "-p", std::to_string(port)}, env, (dir / "master.log").string());
  for (int i = 0; i < 400 && !test::loopbackPortOpen(port); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(test::loopbackPortOpen(port)) << test::readText((dir / "master.log").string());

  for (const std::string name : {"position", "frequency"}) {
    SCOPED_TRACE(name);
    const auto rec = dir / ("rec-" + name);
    const std::string log = (dir / ("live-" + name + ".log")).string();
    ChildProcess live({GHOSTLAB_BINARY, "live", "--master", uri, "--filter", name, "--filter-interval", "0.2", "--record",
                       rec.string(), "--expect-frames", std::to_string(team.frames().size()), "--duration", "30", "--json"},
                      env, log);
    ChildProcess play({"rosbag", "play", "-q", "-d", "1", "-r", "2", bag}, env, (dir / ("play-" + name + ".log")).string());
    EXPECT_EQ(play.wait(std::chrono::seconds(40)), 0) << test::readText((dir / ("play-" + name + ".log")).string());
    ASSERT_EQ(live.wait(std::chrono::seconds(40)), 0) << test::readText(log);

    const Session recorded = io::loadSession(rec.string());
    ASSERT_EQ(recorded.frames().size(), team.frames().size());
    ASSERT_TRUE(recorded.hasTruth());
    const Mask once = makeFilter(name)->run(recorded);
    const auto values = io::readLabelValues(rec / "filter" / "mask.label");
    ASSERT_EQ(values.size(), recorded.pointCount());
    EXPECT_EQ(Mask(values.begin(), values.end()), once);
    EXPECT_TRUE(std::filesystem::exists(rec / "filter" / "params.json"));

    // The report: per-robot kept / removed and ghosts, adding up to the mask's.
    const std::string text = test::readText(log);
    const auto start = text.find("{\n");
    ASSERT_NE(start, std::string::npos) << text;
    const auto j = nlohmann::json::parse(text.substr(start));
    const auto& f = j.at("filter");
    EXPECT_EQ(f.at("name"), name);
    EXPECT_EQ(f.at("incremental").get<bool>(), name == "position");
    EXPECT_GE(f.at("runs").get<std::size_t>(), 2u);  // while streaming, and the final run
    const std::size_t removed = std::size_t(std::count(once.begin(), once.end(), std::uint8_t(0)));
    EXPECT_EQ(f.at("removed").get<std::size_t>(), removed);
    EXPECT_GT(removed, 0u);
    std::size_t robotsRemoved = 0, ghosts = 0, ghostsRemoved = 0;
    for (const auto& r : f.at("robots")) {
      robotsRemoved += r.at("removed").get<std::size_t>();
      ghosts += r.at("ghosts").get<std::size_t>();
      ghostsRemoved += r.at("ghosts_removed").get<std::size_t>();
    }
    EXPECT_EQ(robotsRemoved, removed);
    EXPECT_EQ(ghosts, recorded.truth().countGhosts());
    EXPECT_EQ(f.at("ghosts_removed").get<std::size_t>(), ghostsRemoved);
    EXPECT_GT(ghostsRemoved, 0u);
    // Transport latency of a replayed bag: a delivery delay, not the recording's age.
    for (const auto& r : j.at("robots")) EXPECT_LT(r.at("latency_s").get<double>(), 1.0) << r.dump();
  }
}
#endif  // GHOSTLAB_WITH_ROS
