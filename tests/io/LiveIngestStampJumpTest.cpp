// Stamps that jump by hours (a corrupted header, a clock reset) in the live ingest: refused
// and counted, the stream around them untouched (nothing "late", the time line unstretched);
// three that agree are a new time base; an odometry sample that jumps places nothing.
#include <gtest/gtest.h>

#include <cstring>

#include "io/FrameSource.h"
#include "io/ros/LiveIngest.h"

using namespace ghostlab;
using namespace ghostlab::io;

namespace {

struct Cloud {
  std::vector<std::uint8_t> bytes;
  CloudView view;
  explicit Cloud(float x) {
    view.width = 2;
    view.pointStep = 12;
    view.rowStep = 24;
    view.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
    bytes.assign(24, 0);
    std::memcpy(bytes.data(), &x, 4);
    view.data = bytes.data();
    view.dataSize = bytes.size();
  }
};

StampedPose at(double t, double x) {
  StampedPose p;
  p.stamp = t;
  p.translation = {x, 0, 0};
  return p;
}

std::vector<FrameData> popAll(LiveIngest& in) {
  std::vector<FrameData> out;
  FrameData f;
  PoseSource how;
  while (in.pop(f, how)) out.push_back(std::move(f));
  return out;
}

constexpr double kHours3 = 3 * 3600.0;

}  // namespace

TEST(LiveIngestStampJumps, AStampHoursAwayIsRefusedAndTheStreamGoesOn) {
  LiveIngest in({0.05, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  for (int i = 0; i <= 20; ++i) in.onPose(r, LiveIngest::PoseKind::Odometry, at(1000.0 + 0.1 * i, 0.1 * i), 0.05 * i);
  double now = 0;
  for (int i = 0; i < 10; ++i) {
    double stamp = 1000.0 + 0.1 * i;
    if (i == 3) stamp += kHours3;  // forward by hours
    if (i == 6) stamp -= kHours3;  // and back
    in.onCloud(r, stamp, "robot1/base_link", Cloud(float(i)).view, now);
    now += 0.1;
    in.tick(now);
  }
  in.flush();
  const auto frames = popAll(in);
  ASSERT_EQ(frames.size(), 8u);
  for (const FrameData& f : frames) {
    EXPECT_GE(f.meta.stamp, 0.0);
    EXPECT_LE(f.meta.stamp, 1.0);  // the session's time line spans the real second
  }
  const LiveFaults faults = in.faults();
  EXPECT_EQ(faults.stampJumps, 2u);
  EXPECT_EQ(faults.late, 0u);
  EXPECT_EQ(faults.clockJumps, 0u);
  EXPECT_EQ(in.status(now)[0].stampJumps, 2u);
}

TEST(LiveIngestStampJumps, ThreeStampsThatAgreeAreANewTimeBase) {
  LiveIngest in({0.05, 100.0, 2.0});
  const int r = in.addRobot("robot1");
  double now = 0;
  for (int i = 0; i < 10; ++i) {
    const double stamp = 1000.0 + 0.1 * i + (i >= 4 ? kHours3 : 0.0);  // the clock is set forward at i = 4
    in.onPose(r, LiveIngest::PoseKind::Odometry, at(stamp, 0.1 * i), now);
    in.onCloud(r, stamp, "robot1/base_link", Cloud(float(i)).view, now);
    now += 0.1;
    in.tick(now);
  }
  in.flush();
  const auto frames = popAll(in);
  // 0-3 in the old base; 4 and 5 refused; 6 confirms the new base, 6-9 follow.
  ASSERT_EQ(frames.size(), 8u);
  EXPECT_FLOAT_EQ(frames[4].points.xyz[0], 6.0f);
  const LiveFaults faults = in.faults();
  EXPECT_EQ(faults.stampJumps, 4u);  // two clouds and two odometry samples
  EXPECT_EQ(faults.clockJumps, 2u);  // the clouds' base and the odometry's
  EXPECT_EQ(faults.late, 0u);
}

TEST(LiveIngestStampJumps, AnOdometrySampleThatJumpsPlacesNothing) {
  LiveIngest in({0.05, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  in.onPose(r, LiveIngest::PoseKind::Odometry, at(1000.0, 0.0), 0.0);
  in.onPose(r, LiveIngest::PoseKind::Odometry, at(1000.0 + kHours3, 500.0), 0.0);  // refused
  in.onPose(r, LiveIngest::PoseKind::Odometry, at(1002.0, 2.0), 0.0);
  in.onCloud(r, 1001.0, "robot1/base_link", Cloud(1).view, 0.0);
  in.flush();
  const auto frames = popAll(in);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0].meta.odometry.x, 1.0, 1e-6);  // halfway between the two real samples
  EXPECT_EQ(in.faults().stampJumps, 1u);
}
