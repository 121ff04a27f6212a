// The Connect tab's logic without a master: frames a live source has ready stream into the
// viewer's session as they come (robots joining on the way), nothing is waited for, and the
// status table's texts.
#include <gtest/gtest.h>

#include "QueuedLiveSource.h"
#include "ui/app/LiveBinding.h"
#include "ui/panels/ConnectPanel.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {
/// A live source fed by the test: robots and frames appear between pumps.
class ScriptedLiveSource : public livetest::QueuedLiveSource {
 public:
  std::string name() const override { return "scripted-live"; }
  void addRobot(const std::string& n) {
    Robot r;
    r.id = int(robots_.size());
    r.name = n;
    robots_.push_back(r);
  }
  void addFrame(int robot, double stamp, std::size_t points) {
    FrameData f;
    f.meta.robot = robot;
    f.meta.stamp = stamp;
    f.meta.estimate = Pose2{double(robot), stamp, 0};
    f.meta.sensorPose = f.meta.estimate.toIsometry();
    for (std::size_t i = 0; i < points; ++i) f.points.xyz.insert(f.points.xyz.end(), {float(i), 0.0f, 1.0f});
    ready_.push_back(std::move(f));
  }
};
}  // namespace

TEST(ConnectPanel, FramesStreamIntoTheShownSessionAsTheyArrive) {
  ScriptedLiveSource src;
  Session s;
  EXPECT_EQ(LiveBinding::pump(src, s), 0u);  // nothing yet: returns at once
  src.addRobot("robot1");
  src.addFrame(0, 0.0, 10);
  src.addFrame(0, 0.5, 12);
  EXPECT_EQ(LiveBinding::pump(src, s), 2u);
  EXPECT_EQ(s.frames().size(), 2u);
  EXPECT_EQ(s.pointCount(), 22u);
  ASSERT_EQ(s.robots.size(), 1u);
  // A second robot joins later; its frames append after what is already fused.
  src.addRobot("robot2");
  src.addFrame(1, 0.7, 5);
  src.addFrame(0, 1.0, 3);
  EXPECT_EQ(LiveBinding::pump(src, s), 2u);
  ASSERT_EQ(s.robots.size(), 2u);
  EXPECT_EQ(s.robots[1].name, "robot2");
  EXPECT_EQ(s.pointCount(), 30u);
  EXPECT_EQ(s.frames()[2].meta.robot, 1);
  EXPECT_EQ(s.frames()[2].offset, 22u);  // nothing already fused moved
  // The world points of the streamed frame sit at its pose.
  EXPECT_FLOAT_EQ(s.cloud().point(22).x(), 1.0f);
  EXPECT_FLOAT_EQ(s.cloud().point(22).y(), 0.7f);
}

TEST(ConnectPanel, StatusTableTexts) {
  EXPECT_EQ(lastSeenText(-1), "never");
  EXPECT_EQ(lastSeenText(2.25), "2.2 s ago");
  EXPECT_EQ(lastSeenText(0.0), "0.0 s ago");
}

TEST(ConnectPanel, TheTabIsOfferedInEveryBuildTheRos1MasterOnlyWithRos) {
  LiveBinding b;
  EXPECT_TRUE(LiveBinding::available());  // a ROS 2 Foxglove bridge needs no ROS install
  EXPECT_EQ(b.tabForPanel(), &b.tab);
#ifdef GHOSTLAB_WITH_ROS
  EXPECT_TRUE(b.tab.ros1Available);
  EXPECT_EQ(b.tab.transport, LiveTransport::Ros1Master);
#else
  EXPECT_FALSE(b.tab.ros1Available);
  EXPECT_EQ(b.tab.transport, LiveTransport::FoxgloveBridge);
#endif
  EXPECT_FALSE(b.tab.connected);
}
