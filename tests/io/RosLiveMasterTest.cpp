// The live round trip through a real master: a `rosmaster` on a free loopback port,
// `rosbag play` of a bag GhostLab exported, and RosLiveSource must fuse every frame; then
// the master is killed and restarted on the same port and a second bag still arrives
// (re-registration counted). Everything runs on 127.0.0.1; child processes are always
// killed (ChildProcess). One RosLiveSource per process (roscpp's node is process-wide),
// so this is one test.
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>

#include "io/FrameSource.h"
#include "io/SessionReader.h"
#include "io/SessionWriter.h"
#include "io/ros/RosBagWriter.h"
#include "io/ros/RosLiveSource.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

using namespace ghostlab;
using namespace ghostlab::io;
using ghostlab::test::ChildProcess;
using ghostlab::test::TempDir;

namespace {

Session streamSession(int framesPerRobot) {
  Session s;
  s.name = "stream";
  for (int r = 0; r < 2; ++r) {
    Robot rb;
    rb.id = r;
    rb.name = "robot" + std::to_string(r + 1);
    rb.mount.translation() = Eigen::Vector3d(0.1, 0, 0.4);
    s.robots.push_back(rb);
  }
  for (int k = 0; k < framesPerRobot; ++k)
    for (int r = 0; r < 2; ++r) {
      FrameData d;
      d.meta.robot = r;
      d.meta.stamp = 0.05 * k + 0.01 * r;
      d.meta.odometry = Pose2{1.0 + 0.02 * k, 1.0 + r, 0.01 * k};
      const std::size_t n = 500 + 10 * std::size_t(k) + std::size_t(r);
      for (std::size_t i = 0; i < n; ++i)
        d.points.xyz.insert(d.points.xyz.end(), {1.0f + 0.001f * float(i), 0.01f * float(k), 0.2f});
      s.append(std::move(d));
    }
  return s;
}



}  // namespace

TEST(RosLiveMaster, EveryPlayedFrameIsFusedAndAMasterRestartIsSurvived) {
  if (!test::toolExists("rosmaster") || !test::toolExists("rosbag")) GTEST_SKIP() << "rosmaster/rosbag not installed";
  TempDir dir;
  const int perRobot = 20;
  const Session played = streamSession(perRobot);
  const std::string bag1 = (dir / "first.bag").string(), bag2 = (dir / "second.bag").string();
  writeRosBag(played, bag1, nullptr, 1.0e9);
  writeRosBag(played, bag2, nullptr, 1.0e9 + 100.0);  // later stamps: a new run after the restart

  const int port = test::freeLoopbackPort();
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  const std::vector<std::string> env{"ROS_MASTER_URI=" + uri, "ROS_IP=127.0.0.1",
                                     "ROS_HOME=" + (dir / "roshome").string(), "PYTHONUNBUFFERED=1"};
  auto startMaster = [&] {
    return ChildProcess({"rosmaster", "--core", "-p", std::to_string(port)}, env, (dir / "master.log").string());
  };
  ChildProcess master = startMaster();
  ASSERT_TRUE(test::waitFor([&] { return test::loopbackPortOpen(port); }, 20)) << test::readText((dir / "master.log").string());

  // roscpp writes its logs under $ROS_HOME (default ~/.ros): keep them in the temp dir.
  ::setenv("ROS_HOME", (dir / "roshome").c_str(), 1);
  RosLiveOptions opt;
  opt.masterUri = uri;
  opt.pollInterval = 0.1;
  RosLiveSource live(opt);
  Session fused;
  auto drainUntil = [&](std::size_t frames, double seconds) {
    return test::waitFor([&] {
      appendAll(live, fused);
      return fused.frames().size() >= frames;
    }, seconds);
  };

  {
    ChildProcess play({"rosbag", "play", "-q", "-d", "1.5", bag1}, env, (dir / "play1.log").string());
    EXPECT_EQ(play.wait(std::chrono::seconds(60)), 0) << test::readText((dir / "play1.log").string());
  }
  ASSERT_TRUE(drainUntil(played.frames().size(), 10)) << fused.frames().size() << " frames fused";
  EXPECT_EQ(fused.frames().size(), played.frames().size());
  EXPECT_EQ(fused.pointCount(), played.pointCount());
  ASSERT_EQ(fused.robots.size(), 2u);
  EXPECT_EQ(fused.robots[0].name, played.robots[0].name);
  EXPECT_TRUE(fused.robots[1].mount.isApprox(played.robots[1].mount, 1e-12));
  for (std::size_t i = 0; i < played.frames().size(); ++i) {
    ASSERT_EQ(fused.frames()[i].count, played.frames()[i].count) << i;
    EXPECT_TRUE(fused.frames()[i].meta.sensorPose.isApprox(played.frames()[i].meta.sensorPose, 1e-9)) << i;
  }
  EXPECT_EQ(live.faults().totalMalformed(), 0u);
  EXPECT_EQ(live.faults().late, 0u);
  const auto status = live.status();
  ASSERT_EQ(status.size(), 2u);
  EXPECT_EQ(status[0].frames, std::size_t(perRobot));
  EXPECT_GT(status[0].rateHz, 0.0);

  // The master goes away and comes back on the same port.
  master.stop();
  ASSERT_TRUE(test::waitFor([&] { return !live.master().up; }, 10));
  master = startMaster();
  ASSERT_TRUE(test::waitFor([&] { return test::loopbackPortOpen(port); }, 20));
  ASSERT_TRUE(test::waitFor([&] { return live.faults().masterReconnects == 1; }, 10));
  EXPECT_EQ(live.faults().masterLost, 1u);
  {
    ChildProcess play({"rosbag", "play", "-q", "-d", "1.5", bag2}, env, (dir / "play2.log").string());
    EXPECT_EQ(play.wait(std::chrono::seconds(60)), 0) << test::readText((dir / "play2.log").string());
  }
  ASSERT_TRUE(drainUntil(2 * played.frames().size(), 10)) << fused.frames().size() << " frames fused";
  EXPECT_EQ(fused.pointCount(), 2 * played.pointCount());
  EXPECT_EQ(live.faults().late, 0u);
  // Nothing fused before the restart was touched.
  EXPECT_TRUE(fused.frames()[0].meta.sensorPose.isApprox(played.frames()[0].meta.sensorPose, 1e-9));
  EXPECT_NEAR(fused.frames()[played.frames().size()].meta.stamp, 100.0, 1e-6);

  live.close();
  appendAll(live, fused);
  EXPECT_TRUE(live.done());
  EXPECT_EQ(fused.frames().size(), 2 * played.frames().size());

  // The live session records as a session log.
  writeSession(fused, dir / "recorded");
  SessionReader back(dir / "recorded");
  const Session again = readAll(back);
  EXPECT_EQ(again.pointCount(), fused.pointCount());
}
#endif  // GHOSTLAB_WITH_ROS
