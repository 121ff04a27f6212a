// A ROS 1 live stream under abuse, through a real master and `rosbag play`: the master is
// killed and restarted 20 times, and between restarts the team plays on, sometimes with
// stamps hours ahead (refused, counted) and once at 20x its rate. Nothing crashes, every
// refused message is counted, memory stays bounded (the peak is printed), and afterwards
// the session holds exactly the frames that were accepted, each with its points and pose.
// (The Foxglove stream's abuse test is Ros2LiveJoinTest's LiveFoxglove.UnderAbuse...)
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <thread>

#include "io/FrameSource.h"
#include "io/ros/RosBagWriter.h"
#include "io/ros/RosLiveSource.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

using namespace ghostlab;
using namespace ghostlab::io;
using ghostlab::test::ChildProcess;
using ghostlab::test::TempDir;

namespace {

constexpr int kRestarts = 20;

constexpr double kJump = 3 * 3600.0;  // s

/// Two robots, `frames` frames each, point counts that tell the frames apart; with
/// `jumps`, frames 3 and 4 of each robot are stamped 3 hours ahead (a clock glitch).
Session team(int frames, int tag, bool jumps) {
  Session s;
  s.name = "abuse";
  for (int r = 0; r < 2; ++r) {
    Robot rb;
    rb.id = r;
    rb.name = "robot" + std::to_string(r + 1);
    rb.mount.translation() = Eigen::Vector3d(0.1, 0, 0.4);
    s.robots.push_back(rb);
  }
  for (int k = 0; k < frames; ++k)
    for (int r = 0; r < 2; ++r) {
      FrameData d;
      d.meta.robot = r;
      d.meta.stamp = 0.05 * k + 0.01 * r + (jumps && (k == 3 || k == 4) ? kJump : 0.0);
      d.meta.odometry = Pose2{1.0 + 0.02 * k, 1.0 + r, 0.01 * k};
      const std::size_t n = 100 + 7 * std::size_t(tag) + std::size_t(k) * 2 + std::size_t(r);
      for (std::size_t i = 0; i < n; ++i)
        d.points.xyz.insert(d.points.xyz.end(), {1.0f + 0.001f * float(i), 0.01f * float(k), 0.2f});
      s.append(std::move(d));
    }
  return s;
}


}  // namespace

TEST(RosLiveUnderAbuse, TwentyMasterRestartsStampJumpsAndAFloodKeepExactlyTheAcceptedFrames) {
  if (!test::toolExists("rosmaster") || !test::toolExists("rosbag")) GTEST_SKIP() << "rosmaster/rosbag not installed";
  TempDir dir;
  const int port = test::freeLoopbackPort();
  const std::string uri = "http://127.0.0.1:" + std::to_string(port);
  const std::vector<std::string> env{"ROS_MASTER_URI=" + uri, "ROS_IP=127.0.0.1",
                                     "ROS_HOME=" + (dir / "roshome").string(), "PYTHONUNBUFFERED=1"};
  auto startMaster = [&] {
    return ChildProcess({"rosmaster", "--core", "-p", std::to_string(port)}, env, (dir / "master.log").string());
  };
  ChildProcess master = startMaster();
  ASSERT_TRUE(test::waitFor([&] { return test::loopbackPortOpen(port); }, 20)) << test::readText((dir / "master.log").string());
  ::setenv("ROS_HOME", (dir / "roshome").c_str(), 1);
  RosLiveOptions opt;
  opt.masterUri = uri;
  opt.pollInterval = 0.1;
  RosLiveSource live(opt);
  Session fused;

  // Cycle i plays the team on from the last (10 s a cycle). In cycles 6 and 13 two frames
  // of each robot are stamped 3 hours ahead: refused (two, not the three that would make a
  // new time base: io/ros/StampJumpGuard). Cycle 9
  // plays 40 frames a robot at 20x their rate.
  std::size_t played = 0, jumped = 0;
  std::map<long long, std::size_t> pointsAt;  // every frame to be accepted: stamp (us) -> points
  for (int cycle = 0; cycle <= kRestarts; ++cycle) {
    if (cycle > 0) {
      master.stop();
      ASSERT_TRUE(test::waitFor([&] { return !live.master().up; }, 20)) << "cycle " << cycle;
      master = startMaster();
      ASSERT_TRUE(test::waitFor([&] { return test::loopbackPortOpen(port); }, 20)) << "cycle " << cycle;
      ASSERT_TRUE(test::waitFor([&] { return live.faults().masterReconnects == std::size_t(cycle); }, 20)) << "cycle " << cycle;
    }
    const bool jump = cycle == 6 || cycle == 13, flood = cycle == 9;
    const Session t = team(flood ? 40 : 6, cycle, jump);
    const double origin = 1.0e9 + 10.0 * cycle;
    const std::string bag = (dir / ("cycle" + std::to_string(cycle) + ".bag")).string();
    writeRosBag(t, bag, nullptr, origin);
    for (const Frame& f : t.frames()) {
      if (f.meta.stamp > kJump / 2) ++jumped;
      else pointsAt[std::llround((origin - 1.0e9 + f.meta.stamp) * 1e6)] = f.count;
    }
    played += t.frames().size();
    // (The bag records each message at its stamp: --skip-empty plays the frames 3 hours on
    // at once, after the rest of the cycle, instead of 3 hours later.)
    ChildProcess play({"rosbag", "play", "-q", "-d", "1.5", "--skip-empty=1", "-r", flood ? "20" : "1", bag}, env,
                      (dir / "play.log").string());
    EXPECT_EQ(play.wait(std::chrono::seconds(60)), 0) << test::readText((dir / "play.log").string());
    ASSERT_TRUE(test::waitFor([&] {
      appendAll(live, fused);
      return fused.frames().size() >= played - jumped;
    }, 20)) << "cycle " << cycle << ": " << fused.frames().size() << " fused of " << played - jumped;
  }
  live.close();
  appendAll(live, fused);

  const LiveFaults& f = live.faults();
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  std::printf("[ abuse ] %d master restarts (lost %zu, reconnected %zu); played %zu frames, %zu stamped hours ahead: "
              "fused %zu; refused stamps %zu (clouds and their poses), new time bases %zu, late %zu, malformed %zu, "
              "robots back after silence %zu; peak RSS %.0f MB\n",
              kRestarts, f.masterLost, f.masterReconnects, played, jumped, fused.frames().size(), f.stampJumps,
              f.clockJumps, f.late, f.totalMalformed(), f.reconnects, double(usage.ru_maxrss) / 1024.0);
  EXPECT_EQ(f.masterLost, std::size_t(kRestarts));
  EXPECT_EQ(f.masterReconnects, std::size_t(kRestarts));
  // Exactly the accepted frames: every frame but the jumped ones, each once.
  EXPECT_EQ(fused.frames().size(), played - jumped);
  EXPECT_GE(f.stampJumps, jumped);
  EXPECT_EQ(f.clockJumps, 0u);
  EXPECT_EQ(f.late, 0u);
  EXPECT_EQ(f.totalMalformed(), 0u);
  // Each fused frame is one that was played, whole: its stamp names it, its points match.
  std::size_t points = 0;
  std::map<long long, int> seen;
  for (const Frame& fr : fused.frames()) {
    const long long key = std::llround(fr.meta.stamp * 1e6);
    bool found = false;
    for (long long k : {key, key - 1, key + 1})  // (a microsecond of rounding)
      if (const auto it = pointsAt.find(k); it != pointsAt.end() && !found) {
        EXPECT_EQ(fr.count, it->second) << "frame at " << fr.meta.stamp;
        EXPECT_EQ(++seen[it->first], 1) << "fused twice: the frame at " << fr.meta.stamp;
        found = true;
      }
    EXPECT_TRUE(found) << "a fused frame no cycle played, at " << fr.meta.stamp;
    points += fr.count;
  }
  EXPECT_EQ(fused.pointCount(), points);
  // Bounded: the whole run (roscpp, 21 bags' frames) in well under a GB.
  EXPECT_LT(usage.ru_maxrss, 1024L * 1024L);
}
#endif  // GHOSTLAB_WITH_ROS
