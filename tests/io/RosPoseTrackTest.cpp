// Pose interpolation at cloud stamps, the tf tree and the topic mapping (plain C++).
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <cmath>

#include "io/ros/PoseTrack.h"
#include "io/ros/RosTopicMap.h"
#include "io/ros/TransformTree.h"

using namespace ghostlab;
using namespace ghostlab::io;

namespace {
StampedPose yawPose(double t, double x, double y, double yaw) {
  StampedPose p;
  p.stamp = t;
  p.translation = {x, y, 0};
  p.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  p.covariance = Eigen::Matrix3d::Identity() * t;
  return p;
}
double yawOf(const StampedPose& p) {
  const Eigen::Vector3d ax = p.rotation * Eigen::Vector3d::UnitX();
  return std::atan2(ax.y(), ax.x());
}
}  // namespace

TEST(RosPoseTrack, InterpolatesTranslationRotationAndCovarianceAtTheStamp) {
  PoseTrack t;
  t.add(yawPose(10.0, 0, 0, 0));
  t.add(yawPose(11.0, 2, -1, M_PI / 2));
  StampedPose p;
  bool clamped = true;
  ASSERT_TRUE(t.at(10.25, p, &clamped));
  EXPECT_FALSE(clamped);
  EXPECT_NEAR(p.translation.x(), 0.5, 1e-12);
  EXPECT_NEAR(p.translation.y(), -0.25, 1e-12);
  EXPECT_NEAR(yawOf(p), M_PI / 8, 1e-12);  // slerp about one axis is linear in angle
  EXPECT_NEAR(p.covariance(0, 0), 10.25, 1e-12);
  ASSERT_TRUE(t.at(11.0, p, &clamped));  // an exact stamp gives that pose
  EXPECT_NEAR(p.translation.x(), 2.0, 1e-12);
}

TEST(RosPoseTrack, RotationTakesTheShortWayAcrossPi) {
  PoseTrack t;
  t.add(yawPose(0.0, 0, 0, M_PI - 0.1));
  t.add(yawPose(1.0, 0, 0, -M_PI + 0.1));
  StampedPose p;
  ASSERT_TRUE(t.at(0.5, p));
  EXPECT_NEAR(std::abs(yawOf(p)), M_PI, 1e-9);
}

TEST(RosPoseTrack, PosesAddedOutOfOrderAreSortedAndEndsClamp) {
  PoseTrack t;
  t.add(yawPose(3.0, 3, 0, 0));
  t.add(yawPose(1.0, 1, 0, 0));
  t.add(yawPose(2.0, 2, 0, 0));
  StampedPose p;
  bool clamped = false;
  ASSERT_TRUE(t.at(1.5, p, &clamped));
  EXPECT_NEAR(p.translation.x(), 1.5, 1e-12);
  ASSERT_TRUE(t.at(0.5, p, &clamped));
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(p.translation.x(), 1.0, 1e-12);
  ASSERT_TRUE(t.at(9.0, p, &clamped));
  EXPECT_TRUE(clamped);
  EXPECT_NEAR(p.translation.x(), 3.0, 1e-12);
  t.forgetBefore(2.5);
  EXPECT_EQ(t.size(), 2u);  // keeps the pose before 2.5 for interpolation
  ASSERT_TRUE(t.at(2.5, p));
  EXPECT_NEAR(p.translation.x(), 2.5, 1e-12);
  PoseTrack empty;
  EXPECT_FALSE(empty.at(0, p));
}

TEST(RosTransformTree, ComposesChainsInBothDirections) {
  TransformTree tree;
  Eigen::Isometry3d baseFromMast = Eigen::Isometry3d::Identity();
  baseFromMast.translation() = Eigen::Vector3d(0.1, 0, 0.3);
  Eigen::Isometry3d mastFromLaser = Eigen::Isometry3d::Identity();
  mastFromLaser.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  mastFromLaser.translation() = Eigen::Vector3d(0, 0, 0.2);
  tree.set("/r1/base_link", "r1/mast", baseFromMast);
  tree.set("r1/mast", "r1/laser", mastFromLaser);
  Eigen::Isometry3d t;
  ASSERT_TRUE(tree.lookup("r1/base_link", "r1/laser", t));
  const Eigen::Vector3d p = t * Eigen::Vector3d(1, 0, 0);  // laser x is base y
  EXPECT_NEAR(p.x(), 0.1, 1e-12);
  EXPECT_NEAR(p.y(), 1.0, 1e-12);
  EXPECT_NEAR(p.z(), 0.5, 1e-12);
  ASSERT_TRUE(tree.lookup("r1/laser", "/r1/base_link", t));
  EXPECT_TRUE((t * Eigen::Vector3d(0.1, 1.0, 0.5)).isApprox(Eigen::Vector3d(1, 0, 0), 1e-12));
  ASSERT_TRUE(tree.lookup("r1/mast", "r1/mast", t));
  EXPECT_TRUE(t.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(tree.lookup("r2/base_link", "r1/laser", t));
}

TEST(RosTopicMap, FindsRobotsByNamespaceInNaturalOrder) {
  const std::vector<TopicInfo> topics{
      {"/robot10/points", "sensor_msgs/PointCloud2"},
      {"/robot2/points", "sensor_msgs/PointCloud2"},
      {"/robot2/odom", "nav_msgs/Odometry"},
      {"/robot2/ground_truth", "nav_msgs/Odometry"},
      {"/robot2/amcl_pose", "geometry_msgs/PoseWithCovarianceStamped"},
      {"/robot10/odom", "nav_msgs/Odometry"},
      {"/robot10/camera/depth/points", "sensor_msgs/PointCloud2"},
      {"/tf", "tf2_msgs/TFMessage"},
      {"/chatter", "std_msgs/String"},
  };
  const RosTopicMap m = RosTopicMap::discover(topics);
  ASSERT_EQ(m.robots.size(), 2u);
  EXPECT_EQ(m.robots[0].name, "robot2");
  EXPECT_EQ(m.robots[0].odom, "/robot2/odom");
  EXPECT_EQ(m.robots[0].truth, "/robot2/ground_truth");
  EXPECT_EQ(m.robots[0].pose, "/robot2/amcl_pose");
  EXPECT_EQ(m.robots[1].name, "robot10");
  EXPECT_EQ(m.robots[1].clouds.size(), 2u);
  int robot = -1;
  EXPECT_EQ(m.roleOf("/robot10/camera/depth/points", robot), TopicRole::Cloud);
  EXPECT_EQ(robot, 1);
  EXPECT_EQ(m.roleOf("/robot2/ground_truth", robot), TopicRole::Truth);
  EXPECT_EQ(m.roleOf("/tf", robot), TopicRole::Tf);
  EXPECT_EQ(m.roleOf("/chatter", robot), TopicRole::Ignored);

  // Live discovery appends robots, never reorders them.
  RosTopicMap live = m;
  EXPECT_EQ(live.extend({{"/robot1/points", "sensor_msgs/PointCloud2"}, {"/robot1/odom", "nav_msgs/Odometry"}}), 1u);
  ASSERT_EQ(live.robots.size(), 3u);
  EXPECT_EQ(live.robots[0].name, "robot2");
  EXPECT_EQ(live.robots[2].name, "robot1");
  EXPECT_EQ(live.robots[2].odom, "/robot1/odom");
  EXPECT_EQ(live.extend(topics), 0u);
}

// A fuzz finding (mcap): a corrupt log gave the team's /robot_description a cloud's type.
// Discovery made it a robot's cloud, roleOf still called it the description topic, and the
// log reader indexed the robots with -1 (a segfault in `ghostlab info`). A topic has one role.
TEST(RosTopicMap, TheTeamsOwnTopicsNeverBecomeARobotsCloud) {
  const std::vector<TopicInfo> topics{
      {"/robot1/points", "sensor_msgs/PointCloud2"},
      {"/robot_description", "sensor_msgs/PointCloud2"},
      {"/tf", "sensor_msgs/LaserScan"},
      {"/tf_static", "sensor_msgs/PointCloud2"},
  };
  const RosTopicMap m = RosTopicMap::discover(topics);
  ASSERT_EQ(m.robots.size(), 1u);
  EXPECT_EQ(m.robots[0].name, "robot1");
  EXPECT_EQ(m.robots[0].clouds, std::vector<std::string>{"/robot1/points"});
  int robot = 0;
  EXPECT_EQ(m.roleOf("/robot_description", robot), TopicRole::Description);
  EXPECT_EQ(robot, -1);
}

TEST(RosTopicMap, ConfigOverridesMappingAndNamesBadKeys) {
  const RosConfig c = parseRosConfig(R"({"robots": [{"name": "alpha", "points": ["/a/c1", "/a/c2"],
      "odom": "/a/odometry", "sensor": "stereo", "body_frame": "alpha_base"}], "reorder_window": 0.5,
      "stale_after": 3})", "team.json");
  ASSERT_EQ(c.robots.size(), 1u);
  EXPECT_EQ(c.robots[0].sensor, SensorKind::Stereo);
  EXPECT_EQ(c.robots[0].bodyFrame, "alpha_base");
  EXPECT_DOUBLE_EQ(c.reorderWindow, 0.5);
  EXPECT_DOUBLE_EQ(c.staleAfter, 3.0);
  const RosTopicMap m = RosTopicMap::make(c, {{"/robot1/points", "sensor_msgs/PointCloud2"}});
  ASSERT_EQ(m.robots.size(), 1u);
  int robot;
  EXPECT_EQ(m.roleOf("/a/c2", robot), TopicRole::Cloud);
  EXPECT_EQ(m.roleOf("/robot1/points", robot), TopicRole::Ignored);

  auto errorOf = [](const std::string& json) {
    try {
      parseRosConfig(json, "team.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(errorOf(R"({"robots": [{"name": "a"}]})"), "team.json: robots[0].points is missing");
  EXPECT_EQ(errorOf(R"({"robots": [{"name": "a", "points": "/p", "sensor": "sonar"}]})"),
            "team.json: robots[0].sensor: unknown sensor kind 'sonar'");
  EXPECT_EQ(errorOf(R"({"stale_after": "soon"})"), "team.json: 'stale_after' must be a non-negative number of seconds");
  EXPECT_NE(errorOf("{nope").find("team.json: not valid JSON"), std::string::npos);
  // A body's metres go into floats: 1e300 became an infinite box, and no robot is larger
  // than a kilometre.
  for (const char* size : {"[0.5, 1e300, 0.3]", "[0.5, 1001, 0.3]", "[0, 1, 1]"})
    EXPECT_EQ(errorOf(std::string(R"({"robots": [{"name": "a", "points": "/p", "body": {"size": )") + size + "}}]}"),
              "team.json: robots[0].body.size must hold three positive numbers of metres (at most 1000)")
        << size;
  EXPECT_EQ(errorOf(R"({"robots": [{"name": "a", "points": "/p", "body": {"size": [1, 1, 1], "wheel_clearance": -1e300}}]})"),
            "team.json: robots[0].body.wheel_clearance must be a non-negative number of metres (at most 1000)");
  EXPECT_EQ(errorOf(R"({"robots": [{"name": "a", "points": "/p", "body": {"size": [1000, 1, 1]}}]})"), "accepted");
}
#endif  // GHOSTLAB_WITH_ROS
