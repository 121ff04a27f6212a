// Joining a team that is already running: a bag as real robots record it (python3-rosbag,
// no GhostLab team message) is played through a real rosmaster from t0 = 0, 25 % and 50 %
// of the log at 1x and 4x, with the team's static publishers (tf_static and the URDFs,
// latched, as robot_state_publisher keeps them) up before GhostLab subscribes. The session
// `ghostlab live` fuses must equal the same bag read offline from t0 (RecordedLogOptions::
// startOffset): the same frames, sensor poses within 1 mm and 0.05 degrees, and the
// position, body and occupancy masks equal. Two teams: LaserScan robots with only a URDF and
// a localization estimate; PointCloud2 robots with only tf_static and odometry.
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <algorithm>

#include "core/filters/FilterRegistry.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"
#include "io/SessionSource.h"
#include "io/SessionWriter.h"
#include "io/ros/RosBagSource.h"
#include "tests/io/JoinedSessionCheck.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace ros_live_join_test {

using namespace ghostlab;
using namespace ghostlab::io;
using ghostlab::test::ChildProcess;
using ghostlab::test::TempDir;

namespace {

struct JoinCase {
  double fraction, rate;
};

void joinAtEveryOffsetAndRate(const std::string& bagArgs, const std::string& sensorTopicLeaf) {
  GHOSTLAB_REQUIRE_APP();
  if (!test::toolExists("rosmaster") || !test::toolExists("rosbag") || !test::pythonHasRosbag())
    GTEST_SKIP() << "rosmaster/rosbag not installed";
  TempDir dir;
  sim::ScenarioSpec spec = loadScenario("lap-laser");
  spec.maxFramesPerRobot = 30;
  const Session team = sim::simulate(spec, 1);
  writeSession(team, dir / "team");
  const std::string bag = (dir / "team.bag").string();
  std::string out;
  ASSERT_EQ(test::runCommand(test::debianPython() + " " GHOSTLAB_TEST_DATA "/ros/write_team_bag.py " +
                                 (dir / "team").string() + " " + bag + " " + bagArgs,
                             &out),
            0)
      << out;
  const double duration = 0.5 + team.endTime() - std::min(0.0, team.startTime());  // the statics come 0.5 s early

  const int port = test::freeLoopbackPort();
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  const std::vector<std::string> env{"ROS_MASTER_URI=" + uri, "ROS_IP=127.0.0.1",
                                     "ROS_HOME=" + (dir / "roshome").string(), "PYTHONUNBUFFERED=1"};
  ChildProcess master({"rosmaster", "--core", "-p", std::to_string(port)}, env, (dir / "master.log").string());
  for (int i = 0; i < 400 && !test::loopbackPortOpen(port); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(test::loopbackPortOpen(port)) << test::readText((dir / "master.log").string());
  const std::string latchLog = (dir / "latch.log").string();
  ChildProcess statics({test::debianPython(), GHOSTLAB_TEST_DATA "/ros/latch_statics.py", bag}, env, latchLog);
  for (int i = 0; i < 400 && test::readText(latchLog).find("latched") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_NE(test::readText(latchLog).find("latched"), std::string::npos) << test::readText(latchLog);

  for (const JoinCase c : {JoinCase{0, 1}, JoinCase{0.25, 1}, JoinCase{0.5, 1}, JoinCase{0, 4}, JoinCase{0.25, 4},
                           JoinCase{0.5, 4}}) {
    const double t0 = c.fraction * duration;
    const std::string name = "t0-" + std::to_string(int(100 * c.fraction)) + "-x" + std::to_string(int(c.rate));
    SCOPED_TRACE(name);
    RecordedLogOptions opt;
    opt.startOffset = t0;
    RosBagSource offlineSource(bag, opt);
    Session offline = readAll(offlineSource);
    ASSERT_GT(offline.frames().size(), 10u);

    const auto rec = dir / ("rec-" + name);
    const std::string liveLog = (dir / ("live-" + name + ".log")).string();
    ChildProcess live({GHOSTLAB_BINARY, "live", "--master", uri, "--record", rec.string(), "--expect-frames",
                       std::to_string(offline.frames().size()), "--duration", std::to_string(int(duration / c.rate + 20)),
                       "--json"},
                      env, liveLog);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    ChildProcess play({"rosbag", "play", "-q", "-d", "1.5", "-s", std::to_string(t0), "-r", std::to_string(c.rate), bag},
                      env, (dir / ("play-" + name + ".log")).string());
    EXPECT_EQ(play.wait(std::chrono::seconds(60)), 0) << test::readText((dir / ("play-" + name + ".log")).string());
    ASSERT_EQ(live.wait(std::chrono::seconds(60)), 0) << test::readText(liveLog);
    test::expectJoinedEqualsOffline(loadSession(rec.string()), offline, sensorTopicLeaf + " " + name);
  }
}

}  // namespace

TEST(RosLiveJoin, LaserScanRobotsWithAUrdfJoinedAtAnyOffsetMatchTheLogReadOffline) {
  joinAtEveryOffsetAndRate("--laserscan all --urdf --no-tf-static", "scan");
}

TEST(RosLiveJoin, CloudRobotsOnOdometryJoinedAtAnyOffsetMatchTheLogReadOffline) {
  joinAtEveryOffsetAndRate("--no-amcl", "points");
}
#endif  // GHOSTLAB_WITH_ROS

}  // namespace ros_live_join_test
