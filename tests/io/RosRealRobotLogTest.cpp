// Bags as real robots record them, written by python3-rosbag from a simulated team (not by
// GhostLab's writer): no GhostLab team message; LaserScan or PointCloud2 sensors; the mount
// from tf_static or only from the URDF on /NS/robot_description; a recording that began
// late. The import must find names, sensor kinds, bodies and mounts from those messages
// alone, and the filters must remove the same ghosts as on GhostLab's own bag of the team.
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "core/filters/FilterRegistry.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"
#include "io/SessionWriter.h"
#include "io/ros/RosBagSource.h"
#include "io/ros/RosBagWriter.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace ros_real_robot_log_test {

using namespace ghostlab;
using namespace ghostlab::io;
using ghostlab::test::TempDir;

namespace {

constexpr double kOrigin = 1000.0;  // write_team_bag.py's ROS time of session time 0

/// lap-laser seed 1, 40 frames a robot: up-laser (pitched +20 deg) and down-laser (-12 deg).
const Session& team() {
  static const Session s = [] {
    sim::ScenarioSpec spec = loadScenario("lap-laser");
    spec.maxFramesPerRobot = 40;
    return sim::simulate(spec, 1);
  }();
  return s;
}

std::string writeTeamBag(const TempDir& dir, const std::string& name, const std::string& args) {
  const auto session = dir / "team-session";
  if (!std::filesystem::exists(session / "manifest.json")) writeSession(team(), session);
  const std::string bag = (dir / name).string();
  std::string out;
  const int rc = test::runCommand(test::debianPython() + " " + GHOSTLAB_TEST_DATA "/ros/write_team_bag.py " +
                                      session.string() + " " + bag + " " + args,
                                  &out);
  EXPECT_EQ(rc, 0) << out;
  return bag;
}

std::size_t ghostsRemoved(const Session& s, const Mask& keep) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) n += !keep[i] && label::isGhost(s.truth().codes[i]);
  return n;
}

/// Calls f(frame of a, frame of b) for the frames of the same robot and stamp (a bag gives
/// frames of one stamp in its own order).
template <class F>
void forMatchingFrames(const Session& a, const Session& b, F f) {
  for (const Frame& fa : a.frames())
    for (const Frame& fb : b.frames())
      if (fa.meta.robot == fb.meta.robot && std::abs(fa.meta.stamp - fb.meta.stamp) < 1e-6) f(fa, fb);
}

bool skipWithoutRosbag() { return !test::pythonHasRosbag() || std::system("/usr/bin/python3 -c 'import numpy' 2>/dev/null") != 0; }

}  // namespace

TEST(RosRealRobotLog, LaserScansWithOnlyAUrdfGiveNamesKindsBodiesAndMounts) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  const std::string bag = writeTeamBag(dir, "scan.bag", "--laserscan all --urdf --no-tf-static");
  RosBagSource src(bag);
  ASSERT_EQ(src.robots().size(), 2u);
  const Session& t = team();
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    const Robot& r = src.robots()[i];
    EXPECT_EQ(r.name, "robot" + std::to_string(i));  // "up-laser" is no ROS name: the namespace is robotI
    EXPECT_EQ(r.bodySource, "URDF");
    EXPECT_EQ(src.robotInfo()[i].mountSource, "URDF");
    EXPECT_TRUE(r.mount.isApprox(t.robots[i].mount, 1e-9)) << r.mount.matrix() << "\n" << t.robots[i].mount.matrix();
    // The URDF's base and mast boxes, as one floor-standing box.
    const RobotBody& b = t.robots[i].body;
    EXPECT_NEAR(r.body.size.x(), b.size.x(), 1e-5);
    EXPECT_NEAR(r.body.size.z(), b.size.z() + b.mastSize.z(), 1e-5);
    EXPECT_NEAR(r.body.wheelClearance, b.wheelClearance, 1e-5);
  }
  EXPECT_EQ(src.robots()[0].sensor, SensorKind::UpLaser);    // the URDF joint pitches it +20 deg
  EXPECT_EQ(src.robots()[1].sensor, SensorKind::DownLaser);  // and this one -12 deg
  EXPECT_TRUE(src.warnings().empty()) << src.warnings().front();

  const Session s = readAll(src);
  ASSERT_EQ(s.frames().size(), t.frames().size());
  EXPECT_EQ(src.stats().scans, t.frames().size());
  ASSERT_EQ(s.pointCount(), t.pointCount());  // every return is a beam (a closed room: every beam returns)
  float worst = 0;
  forMatchingFrames(s, t, [&](const Frame& a, const Frame& b) {
    ASSERT_EQ(a.count, b.count);
    for (std::size_t k = 0; k < 3 * a.count; ++k)
      worst = std::max(worst, std::abs(s.cloud().xyz[3 * a.offset + k] - t.cloud().xyz[3 * b.offset + k]));
  });
  EXPECT_LT(worst, 1e-4f);  // range and angle through float32, back to x y z
  EXPECT_NEAR(src.stampOrigin(), kOrigin + t.frames().front().meta.stamp, 1e-6);
}

TEST(RosRealRobotLog, CloudsWithTfStaticAndNoUrdfGetBodiesEstimatedFromTheirSightings) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  RosBagSource src(writeTeamBag(dir, "cloud.bag", ""));
  ASSERT_EQ(src.robots().size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(src.robots()[i].bodySource, "default");
    EXPECT_EQ(src.robotInfo()[i].mountSource, "tf");
    // Unorganized clouds, but every point in the sensor's x-y plane: 2-D lasers, down or up
    // by their mount's pitch.
    EXPECT_EQ(src.robots()[i].sensor, team().robots[i].sensor);
    EXPECT_TRUE(src.robots()[i].mount.isApprox(team().robots[i].mount, 1e-9));
  }
  const Session s = readAll(src);
  EXPECT_EQ(s.pointCount(), team().pointCount());
  ASSERT_TRUE(s.hasTruth());
  std::size_t frames = 0;
  forMatchingFrames(s, team(), [&](const Frame& a, const Frame& b) {
    ++frames;
    ASSERT_EQ(a.count, b.count);
    for (std::size_t k = 0; k < a.count; ++k) ASSERT_EQ(s.truth().codes[a.offset + k], team().truth().codes[b.offset + k]);
  });
  EXPECT_EQ(frames, team().frames().size());
  // Nothing in the log gave a body: the session's come from the other robot's sightings.
  for (const Robot& r : s.robots) EXPECT_EQ(r.bodySource.rfind("estimated from ", 0), 0u) << r.bodySource;
}

TEST(RosRealRobotLog, ARecordingThatBeganLateSaysHowManyFramesItMissed) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  const std::string full = writeTeamBag(dir, "full.bag", "--laserscan 1 --urdf");
  // A recorder started 3 s in: what `rosbag record` would have, latched topics included.
  const std::string cut = (dir / "late.bag").string();
  const double start = kOrigin + 3.0;
  std::string out;
  ASSERT_EQ(test::runCommand("rosbag filter " + full + " " + cut + " \"t.to_sec() >= " + std::to_string(start) +
                                 " or topic in ('/tf_static', '/robot0/robot_description', '/robot1/robot_description')\"",
                             &out),
            0)
      << out;
  RosBagSource src(cut);
  const Session& t = team();
  std::size_t before[2] = {0, 0};
  for (const Frame& f : t.frames()) before[f.meta.robot] += kOrigin + f.meta.stamp < start;
  const auto w = src.warnings();
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0], "robot0: " + std::to_string(before[0]) + " frames on /robot0/points came before the log began (the first header seq is " +
                      std::to_string(before[0]) + ")");
  EXPECT_NE(w[1].find("robot1: " + std::to_string(before[1]) + " frames on /robot1/scan"), std::string::npos) << w[1];
  EXPECT_EQ(src.robotInfo()[1].missedBefore, before[1]);
  // Still a laser team with its bodies and mounts: tf_static and the URDF were latched.
  EXPECT_EQ(src.robots()[0].bodySource, "URDF");
  EXPECT_EQ(src.robots()[1].sensor, SensorKind::DownLaser);
  Session s = readAll(src);
  EXPECT_EQ(s.frames().size(), t.frames().size() - before[0] - before[1]);
  EXPECT_EQ(s.importNotes, w);
}

TEST(RosRealRobotLog, ReadingFromAnOffsetSkipsTheEarlierSensorMessagesOnly) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  const std::string bag = writeTeamBag(dir, "scan.bag", "--laserscan all --urdf");
  RecordedLogOptions opt;
  opt.startOffset = 4.0;
  RosBagSource src(bag, opt);
  const Session s = readAll(src);
  // The bag begins 0.5 s before session time 0 (write_team_bag.py's tf_static and URDF).
  const double first = team().frames().front().meta.stamp;
  std::size_t expected = 0;
  for (const Frame& f : team().frames()) expected += f.meta.stamp >= std::min(0.0, first) - 0.5 + 4.0 - 1e-9;
  EXPECT_EQ(s.frames().size(), expected);
  EXPECT_EQ(src.robots()[0].bodySource, "URDF");  // the URDF came before the offset, and counts
}

TEST(RosRealRobotLog, FiltersRemoveTheSameGhostsWithoutTheTeamMessage) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  const std::string own = (dir / "own.bag").string();
  writeRosBag(team(), own, nullptr, kOrigin);
  RosBagSource withTeam(own);
  const Session a = readAll(withTeam);
  RosBagSource without(writeTeamBag(dir, "real.bag", "--urdf"));
  const Session b = readAll(without);
  ASSERT_EQ(a.pointCount(), b.pointCount());
  ASSERT_EQ(a.truth().codes, b.truth().codes);
  for (const std::string name : {"position", "body", "occupancy"}) {
    SCOPED_TRACE(name);
    const Mask ma = makeFilter(name)->run(a), mb = makeFilter(name)->run(b);
    const std::size_t ra = ghostsRemoved(a, ma), rb = ghostsRemoved(b, mb);
    EXPECT_GT(ra, 0u);
    EXPECT_LE(std::max(ra, rb) - std::min(ra, rb), 1u) << "with the team message " << ra << ", without " << rb;
    std::printf("[ team message ] %s: ghosts removed %zu with it, %zu without (of %zu)\n", name.c_str(), ra, rb,
                a.truth().countGhosts());
  }
}

TEST(RosRealRobotLog, AMultiEchoScanGivesEachBeamsFirstEcho) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  const std::string bag = (dir / "echo.bag").string();
  const std::string script = (dir / "echo.py").string();
  {
    std::ofstream py(script);
    py << R"(import math, sys, rosbag, rospy
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserEcho, MultiEchoLaserScan
with rosbag.Bag(sys.argv[1], "w") as bag:
    t = rospy.Time.from_sec(50.0)
    o = Odometry()
    o.header.stamp, o.header.frame_id, o.child_frame_id = t, "r1/odom", "r1/base_link"
    o.pose.pose.orientation.w = 1.0
    bag.write("/r1/odom", o, t)
    m = MultiEchoLaserScan()
    m.header.stamp, m.header.frame_id = t, "r1/base_link"
    m.angle_min, m.angle_increment, m.angle_max = -math.pi / 2, math.pi / 2, math.pi / 2
    m.range_min, m.range_max = 0.1, 10.0
    m.ranges = [LaserEcho([1.0, 2.0]), LaserEcho([]), LaserEcho([3.0, 0.5])]
    m.intensities = [LaserEcho([7.0, 1.0]), LaserEcho([]), LaserEcho([9.0, 1.0])]
    bag.write("/r1/scan", m, t)
)";
  }
  std::string out;
  ASSERT_EQ(test::runCommand(test::debianPython() + " " + script + " " + bag, &out), 0) << out;
  RosBagSource src(bag);
  ASSERT_EQ(src.robots().size(), 1u);
  EXPECT_EQ(src.robots()[0].sensor, SensorKind::Laser2D);  // level: the scan is in the body frame
  const Session s = readAll(src);
  ASSERT_EQ(s.pointCount(), 2u);  // the beam with no echo is dropped
  EXPECT_EQ(src.stats().droppedRanges, 1u);
  EXPECT_NEAR(s.cloud().xyz[1], -1.0, 1e-6);  // -90 deg, first echo 1.0 (not 2.0)
  EXPECT_NEAR(s.cloud().xyz[4], 3.0, 1e-6);   // +90 deg, first echo 3.0 (not 0.5)
  EXPECT_FLOAT_EQ(s.cloud().intensity[0], 7.0f);
  EXPECT_FLOAT_EQ(s.cloud().intensity[1], 9.0f);
}

TEST(RosRealRobotLog, WithoutAnOdometryTopicTheTfToTheBodyGivesThePoses) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  RosBagSource src(writeTeamBag(dir, "tf.bag", "--no-amcl --odom-as-tf"));
  const Session s = readAll(src);
  ASSERT_EQ(s.frames().size(), team().frames().size());
  std::size_t matched = 0;
  forMatchingFrames(s, team(), [&](const Frame& a, const Frame& b) {
    ++matched;
    EXPECT_NEAR(a.meta.odometry.x, b.meta.odometry.x, 1e-9);
    EXPECT_NEAR(a.meta.odometry.y, b.meta.odometry.y, 1e-9);
    EXPECT_NEAR(a.meta.odometry.theta, b.meta.odometry.theta, 1e-9);
  });
  EXPECT_EQ(matched, team().frames().size());
}

TEST(RosRealRobotLog, ABodyFromTheTopicMappingConfigIsTakenAndNamedSo) {
  if (skipWithoutRosbag()) GTEST_SKIP() << "python3-rosbag or python3-numpy is not installed";
  TempDir dir;
  const std::string bag = writeTeamBag(dir, "urdf.bag", "--urdf");
  const RosConfig config = parseRosConfig(R"({"robots": [
      {"name": "robot0", "points": "/robot0/points", "odom": "/robot0/odom", "pose": "/robot0/amcl_pose",
       "body": {"size": [0.7, 0.6, 0.9], "wheel_clearance": 0.02}},
      {"name": "robot1", "points": "/robot1/points", "odom": "/robot1/odom", "description": "/robot1/robot_description"}]})",
                                          "team.json");
  RosBagSource src(bag, config);
  ASSERT_EQ(src.robots().size(), 2u);
  EXPECT_EQ(src.robots()[0].bodySource, "config");  // the config wins over the URDF
  EXPECT_EQ(src.robots()[0].body.size, Eigen::Vector3f(0.7f, 0.6f, 0.9f));
  EXPECT_FLOAT_EQ(src.robots()[0].body.wheelClearance, 0.02f);
  EXPECT_EQ(src.robots()[1].bodySource, "URDF");
  try {
    parseRosConfig(R"({"robots": [{"name": "a", "points": "/a/p", "body": {"size": [0.5, -1, 0.3]}}]})", "bad.json");
    FAIL() << "a negative body size was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "bad.json: robots[0].body.size must hold three positive numbers of metres (at most 1000)");
  }
}
#endif  // GHOSTLAB_WITH_ROS

}  // namespace ros_real_robot_log_test
