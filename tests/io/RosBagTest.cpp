// ROS bags: a bag written by python3-rosbag read with exact counts and interpolated poses;
// GhostLab's export read back as the same session; bad bags refused clearly.
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <cmath>

#include "io/FrameSource.h"
#include "io/ros/RosBagSource.h"
#include "io/ros/RosBagWriter.h"
#include "tests/io/TempDir.h"
#include "tests/ros/RosTestTools.h"

using namespace ghostlab;
using namespace ghostlab::io;
using ghostlab::test::TempDir;

namespace {

std::string writePythonBag(const TempDir& dir, const std::string& extra = "") {
  const std::string bag = (dir / "py.bag").string();
  const std::string cmd = test::debianPython() + " " + GHOSTLAB_TEST_DATA "/ros/write_bag.py " + bag + " " + extra;
  std::string out;
  EXPECT_EQ(test::runCommand(cmd, &out), 0) << out;
  return bag;
}

/// Two robots with mounts, colour on one, intensity on the other, truth labels, odometry
/// with a measurement so the filtered estimate differs from odometry.
Session teamSession() {
  Session s;
  s.name = "export-team";
  for (int r = 0; r < 2; ++r) {
    Robot rb;
    rb.id = r;
    rb.name = r == 0 ? "alpha" : "bravo 2";  // the second is not a valid ROS name
    rb.sensor = r == 0 ? SensorKind::DownLaser : SensorKind::Stereo;
    rb.displayColour = {std::uint8_t(200 + r), 10, 30};
    rb.body.colours[1] = {4, 5, 6};
    rb.body.wheelClearance = 0.05f * float(r);
    if (r == 1) rb.body.centre = {-0.3f, 0.05f};  // its pose is its sensor's, the body behind
    rb.mount.translation() = Eigen::Vector3d(0.1, 0.02 * r, 0.45);
    rb.mount.linear() = Eigen::AngleAxisd(-0.3 - 0.1 * r, Eigen::Vector3d::UnitY()).toRotationMatrix();
    s.robots.push_back(rb);
  }
  Room room;
  room.size = {4.0f, 4.5f, 3.5f};
  room.obstacles.push_back({"table", Eigen::AlignedBox3f(Eigen::Vector3f(1, 1, 0), Eigen::Vector3f(1.8f, 1.6f, 0.75f)), {90, 60, 30}});
  s.room = room;
  for (int k = 0; k < 4; ++k)
    for (int r = 0; r < 2; ++r) {
      FrameData d;
      d.meta.robot = r;
      d.meta.stamp = 0.2 * k + 0.05 * r;
      d.meta.odometry = Pose2{1.0 + 0.3 * k, 1.0 + r, 0.1 * k};
      d.meta.truth = Pose2{1.0 + 0.29 * k, 1.0 + r + 0.01 * k, 0.1 * k - 0.01};
      if (k == 2) d.meta.measurement = PoseMeasurement{Pose2{1.55, 1.0 + r, 0.19}, Eigen::Matrix3d::Identity() * 0.01};
      const std::size_t n = 10 + 5 * std::size_t(k) + std::size_t(r);
      for (std::size_t i = 0; i < n; ++i) {
        d.points.xyz.insert(d.points.xyz.end(), {1.0f + 0.01f * float(i), 0.1f * float(k), -0.2f + 0.001f * float(i * r)});
        d.truth.push_back(i % 5 == 0 ? label::ghostOf(1 - r) : label::kStatic);
        if (r == 1) d.points.rgb.insert(d.points.rgb.end(), {std::uint8_t(i), std::uint8_t(255 - i), std::uint8_t(3 * i)});
        else d.points.intensity.push_back(0.25f * float(i));
      }
      s.append(std::move(d));
    }
  return s;
}

}  // namespace

TEST(RosBag, BagWrittenByPythonRosbagIsReadWithExactCounts) {
  if (!test::pythonHasRosbag()) GTEST_SKIP() << "python3-rosbag is not installed";
  TempDir dir;
  const std::string path = writePythonBag(dir);
  RosBagSource src(path);
  EXPECT_EQ(src.name(), "py");
  EXPECT_EQ(src.frameCountHint(), 5u);
  ASSERT_EQ(src.robots().size(), 2u);
  EXPECT_EQ(src.robots()[0].name, "robot1");
  EXPECT_EQ(src.robots()[1].name, "robot2");
  EXPECT_DOUBLE_EQ(src.stampOrigin(), 100.0);
  // robot1's laser sits 0.2 m ahead and 0.3 m up (tf_static); robot2's cloud is in its body frame.
  EXPECT_TRUE(src.robots()[0].mount.translation().isApprox(Eigen::Vector3d(0.2, 0, 0.3)));
  EXPECT_TRUE(src.robots()[1].mount.isApprox(Eigen::Isometry3d::Identity()));

  Session s = readAll(src);
  ASSERT_EQ(s.frames().size(), 5u);
  EXPECT_EQ(s.pointCount(), 3u * 100u + 2u * 17u);
  EXPECT_EQ(src.stats().droppedInvalid, 6u);
  EXPECT_EQ(src.stats().clampedPoses, 0u);
  std::size_t r1 = 0, r2 = 0;
  for (const Frame& f : s.frames()) {
    if (f.meta.robot == 0) {
      EXPECT_EQ(f.count, 100u);
      EXPECT_EQ(f.meta.droppedInvalid, 0u);
      // Odometry moves +x at 1 m/s from t = 100: the pose is interpolated at the cloud stamp.
      EXPECT_NEAR(f.meta.odometry.x, f.meta.stamp, 1e-9);
      ++r1;
    } else {
      EXPECT_EQ(f.count, 17u);
      EXPECT_EQ(f.meta.droppedInvalid, 3u);
      EXPECT_NEAR(f.meta.estimate.theta, M_PI / 2, 1e-9);
      ++r2;
    }
  }
  EXPECT_EQ(r1, 3u);
  EXPECT_EQ(r2, 2u);
  // First robot1 frame at 100.25: body at x = 0.25, laser 0.2 ahead, point (1, 0, 0) in the laser.
  const Frame& f0 = s.frames().front();
  EXPECT_NEAR(f0.meta.stamp, 0.25, 1e-9);
  EXPECT_NEAR(s.cloud().xyz[3 * f0.offset], 0.25 + 0.2 + 1.0, 1e-5);
  EXPECT_NEAR(s.cloud().xyz[3 * f0.offset + 2], 0.3, 1e-6);
  EXPECT_FLOAT_EQ(s.cloud().intensity[f0.offset + 5], 5.0f);
  // robot2 at (1, 2) facing +y: a point 1 m ahead lands at (1, 3); its packed colour survives.
  const Frame* f2 = nullptr;
  for (const Frame& f : s.frames())
    if (f.meta.robot == 1) {
      f2 = &f;
      break;
    }
  ASSERT_NE(f2, nullptr);
  EXPECT_NEAR(s.cloud().xyz[3 * f2->offset], 1.0 - 0.1, 1e-5);  // column 1: y_local 0.1 -> -x
  EXPECT_NEAR(s.cloud().xyz[3 * f2->offset + 1], 3.0, 1e-5);
  EXPECT_EQ(s.cloud().rgb[3 * f2->offset], 0xFF);
  EXPECT_EQ(s.cloud().rgb[3 * f2->offset + 1], 0x80);
  EXPECT_EQ(s.cloud().rgb[3 * f2->offset + 2], 0x10);
}

TEST(RosBag, BigEndianCloudInABagIsRefusedNamingTopicAndMessage) {
  if (!test::pythonHasRosbag()) GTEST_SKIP() << "python3-rosbag is not installed";
  TempDir dir;
  const std::string path = writePythonBag(dir, "--big-endian");
  RosBagSource src(path);
  try {
    readAll(src);
    FAIL() << "a big-endian cloud was accepted";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    // robot2's second cloud: messages are counted on their own topic, from 0.
    EXPECT_NE(msg.find(path + ": /robot2/points message 1 (stamp 100.6"), std::string::npos) << msg;
    EXPECT_NE(msg.find("big-endian"), std::string::npos) << msg;
  }
}

TEST(RosBag, NotABagIsRefusedNamingTheFile) {
  TempDir dir;
  const std::string path = (dir / "junk.bag").string();
  std::ofstream(path) << "not a bag";
  try {
    RosBagSource src(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": not a readable ROS bag", 0), 0u) << e.what();
  }
}

TEST(RosBag, ExportThenImportGivesTheSameSession) {
  const Session a = teamSession();
  TempDir dir;
  const std::string path = (dir / "team.bag").string();
  writeRosBag(a, path);
  RosBagSource src(path);
  const Session b = readAll(src);

  EXPECT_EQ(b.name, a.name);
  ASSERT_EQ(b.robots.size(), 2u);
  for (std::size_t r = 0; r < 2; ++r) {
    EXPECT_EQ(b.robots[r].id, int(r));
    EXPECT_EQ(b.robots[r].name, a.robots[r].name);
    EXPECT_EQ(b.robots[r].sensor, a.robots[r].sensor);
    EXPECT_EQ(b.robots[r].displayColour, a.robots[r].displayColour);
    EXPECT_EQ(b.robots[r].body.colours, a.robots[r].body.colours);
    EXPECT_FLOAT_EQ(b.robots[r].body.wheelClearance, a.robots[r].body.wheelClearance);
    EXPECT_EQ(b.robots[r].body.centre, a.robots[r].body.centre);
    EXPECT_EQ(b.robots[r].hasBody, a.robots[r].hasBody);
    EXPECT_TRUE(b.robots[r].mount.isApprox(a.robots[r].mount, 1e-12));
  }
  ASSERT_TRUE(b.room.has_value());
  EXPECT_EQ(b.room->size, a.room->size);
  ASSERT_EQ(b.room->obstacles.size(), 1u);
  EXPECT_EQ(b.room->obstacles[0].name, "table");

  ASSERT_EQ(b.frames().size(), a.frames().size());
  for (std::size_t i = 0; i < a.frames().size(); ++i) {
    const Frame& fa = a.frames()[i];
    const Frame& fb = b.frames()[i];
    EXPECT_EQ(fb.meta.robot, fa.meta.robot);
    EXPECT_NEAR(fb.meta.stamp, fa.meta.stamp, 1e-6);  // ns stamps around 1e9 s
    EXPECT_EQ(fb.count, fa.count);
    EXPECT_NEAR(fb.meta.estimate.x, fa.meta.estimate.x, 1e-9);
    EXPECT_NEAR(fb.meta.estimate.y, fa.meta.estimate.y, 1e-9);
    EXPECT_NEAR(fb.meta.estimate.theta, fa.meta.estimate.theta, 1e-9);
    EXPECT_TRUE(fb.meta.covariance.isApprox(fa.meta.covariance, 1e-9) ||
                (fb.meta.covariance - fa.meta.covariance).norm() < 1e-12);
    EXPECT_NEAR(fb.meta.odometry.x, fa.meta.odometry.x, 1e-9);
    EXPECT_NEAR(fb.meta.odometry.theta, fa.meta.odometry.theta, 1e-9);
    ASSERT_TRUE(fb.meta.truth.has_value());
    EXPECT_NEAR(fb.meta.truth->y, fa.meta.truth->y, 1e-9);
    EXPECT_TRUE(fb.meta.sensorPose.isApprox(fa.meta.sensorPose, 1e-9));
    EXPECT_EQ(fb.localXyz, fa.localXyz);  // float32 both ways: bit-exact
  }
  ASSERT_EQ(b.pointCount(), a.pointCount());
  for (std::size_t i = 0; i < 3 * a.pointCount(); ++i) ASSERT_NEAR(b.cloud().xyz[i], a.cloud().xyz[i], 1e-5) << i;
  EXPECT_EQ(b.cloud().rgb, a.cloud().rgb);
  EXPECT_EQ(b.cloud().intensity, a.cloud().intensity);
  for (std::size_t f = 0; f < a.frames().size(); ++f) {
    EXPECT_EQ(b.frames()[f].offset, a.frames()[f].offset) << f;
    EXPECT_EQ(b.frames()[f].count, a.frames()[f].count) << f;
  }
  ASSERT_TRUE(b.hasTruth());
  EXPECT_EQ(b.truth().codes, a.truth().codes);
}

TEST(RosBag, ExportedBagIsAcceptedByRosbagInfo) {
  if (!test::toolExists("rosbag")) GTEST_SKIP() << "rosbag (python3-rosbag) is not installed";
  const Session a = teamSession();
  TempDir dir;
  const std::string path = (dir / "team.bag").string();
  writeRosBag(a, path);
  std::string out;
  ASSERT_EQ(test::runCommand("rosbag info " + path, &out), 0) << out;
  // rosbag info lists "TOPIC  N msgs : TYPE" with alignment spaces.
  auto lineOf = [&](const std::string& topic) {
    const auto p = out.find(topic + " ");
    if (p == std::string::npos) return std::string();
    return out.substr(p, out.find('\n', p) - p);
  };
  auto collapse = [](std::string s) {
    std::string r;
    for (char c : s)
      if (c != ' ' || (!r.empty() && r.back() != ' ')) r += c;
    while (!r.empty() && r.back() == ' ') r.pop_back();
    return r;
  };
  EXPECT_EQ(collapse(lineOf("/alpha/points")), "/alpha/points 4 msgs : sensor_msgs/PointCloud2") << out;
  EXPECT_EQ(collapse(lineOf("/robot1/points")), "/robot1/points 4 msgs : sensor_msgs/PointCloud2") << out;
  EXPECT_EQ(collapse(lineOf("/alpha/pose")), "/alpha/pose 4 msgs : geometry_msgs/PoseWithCovarianceStamped") << out;
  EXPECT_EQ(collapse(lineOf("/robot1/ground_truth")), "/robot1/ground_truth 4 msgs : nav_msgs/Odometry") << out;
  EXPECT_EQ(collapse(lineOf("/tf_static")), "/tf_static 1 msg : tf2_msgs/TFMessage") << out;
}
#endif  // GHOSTLAB_WITH_ROS
