// Live ingest and latched (transient-local) topics: a robot whose URDF or the team's
// /tf_static is subscribed but not yet in does not join without it; it waits, at most
// LiveIngestOptions::latchedGrace after its frame came, then joins with what there is.
#include <gtest/gtest.h>

#include <cstring>

#include "io/FrameSource.h"
#include "io/ros/LiveIngest.h"

using namespace ghostlab;
using namespace ghostlab::io;

namespace {

struct PlanarCloud {
  std::vector<std::uint8_t> bytes;
  CloudView view;
  explicit PlanarCloud(std::size_t n) {
    view.width = std::uint32_t(n);
    view.pointStep = 12;
    view.rowStep = std::uint32_t(12 * n);
    view.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
    bytes.assign(12 * n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const float x = 1.0f + float(i), y = 0.5f;
      std::memcpy(bytes.data() + 12 * i, &x, 4);
      std::memcpy(bytes.data() + 12 * i + 4, &y, 4);
    }
    view.data = bytes.data();
    view.dataSize = bytes.size();
  }
};

const char* kUrdf = R"(<?xml version="1.0"?>
<robot name="r">
  <link name="base_link"><collision><geometry><box size="0.6 0.4 0.3"/></geometry></collision></link>
  <link name="laser"/>
  <joint name="laser_joint" type="fixed">
    <parent link="base_link"/><child link="laser"/><origin xyz="0.2 0 0.45" rpy="0 0 0"/>
  </joint>
</robot>
)";

StampedPose at(double t) {
  StampedPose p;
  p.stamp = t;
  return p;
}

std::size_t popCount(LiveIngest& in) {
  FrameData f;
  PoseSource how;
  std::size_t n = 0;
  while (in.pop(f, how)) ++n;
  return n;
}

}  // namespace

TEST(LiveIngestLatched, ARobotWaitsForItsAwaitedUrdfThenJoinsWithItsMount) {
  LiveIngest in({0.25, 10.0, 2.0, 2.0});
  const int r = in.addRobot("robot0");
  in.awaitLatched(r);
  in.onPose(r, LiveIngest::PoseKind::Odometry, at(100.0), 0.0);
  in.onCloud(r, 100.0, "robot0/laser", PlanarCloud(5).view, 0.0);
  in.tick(0.5);  // past the reorder window: still held, the URDF is on its way
  EXPECT_EQ(popCount(in), 0u);
  EXPECT_TRUE(in.robots().empty());
  in.onDescription(r, kUrdf, "topic /robot0/robot_description");
  in.tick(0.55);
  EXPECT_EQ(popCount(in), 1u);
  ASSERT_EQ(in.robots().size(), 1u);
  EXPECT_TRUE(in.robots()[0].mount.translation().isApprox(Eigen::Vector3d(0.2, 0, 0.45)));
  EXPECT_EQ(in.robots()[0].bodySource, "URDF");
  ASSERT_EQ(in.robotInfo().size(), 1u);
  EXPECT_EQ(in.robotInfo()[0].mountSource, "URDF");
}

TEST(LiveIngestLatched, AnAwaitedTfStaticThatNeverComesHoldsTheRobotOnlyForTheGrace) {
  LiveIngest in({0.25, 10.0, 2.0, 2.0});
  const int r = in.addRobot("robot0");
  in.awaitLatched(-1, true);
  in.onCloud(r, 100.0, "robot0/laser", PlanarCloud(5).view, 0.0);
  in.tick(1.9);
  EXPECT_EQ(popCount(in), 0u);
  in.tick(2.05);
  EXPECT_EQ(popCount(in), 1u);
  ASSERT_EQ(in.robotInfo().size(), 1u);
  EXPECT_EQ(in.robotInfo()[0].mountSource, "none");  // joined with what there was, and said so
  // Joined: awaiting tf_static again (a reconnection) does not hold its frames.
  in.awaitLatched(-1, true);
  in.onCloud(r, 100.1, "robot0/laser", PlanarCloud(5).view, 2.1);
  in.tick(2.4);
  EXPECT_EQ(popCount(in), 1u);
}

TEST(LiveIngestLatched, TfStaticArrivingEndsTheWaitForEveryRobot) {
  LiveIngest in({0.25, 10.0, 2.0, 2.0});
  const int a = in.addRobot("robot0"), b = in.addRobot("robot1");
  in.awaitLatched(-1, true);
  in.onCloud(a, 100.0, "robot0/laser", PlanarCloud(5).view, 0.0);
  in.onCloud(b, 100.0, "robot1/laser", PlanarCloud(5).view, 0.0);
  in.tick(0.5);
  EXPECT_EQ(popCount(in), 0u);
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(0.1, 0, 0.3);
  in.onTransform("robot0/base_link", "robot0/laser", mount);
  in.onTransform("robot1/base_link", "robot1/laser", mount);
  in.onTfStatic();
  in.tick(0.6);
  EXPECT_EQ(popCount(in), 2u);
  ASSERT_EQ(in.robots().size(), 2u);
  EXPECT_EQ(in.robots()[0].name, "robot0");  // stamp ties: the robot listed first
  for (const Robot& rb : in.robots()) EXPECT_TRUE(rb.mount.translation().isApprox(mount.translation()));
}
