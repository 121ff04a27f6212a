// Live ingest faults without a master: reorder window, late messages, malformed clouds,
// stale robots and reconnects, master loss, stamps that jump by hours; poses interpolated at
// the cloud stamps.
#include <gtest/gtest.h>

#include <cstring>

#include "io/FrameSource.h"
#include "io/ros/LiveIngest.h"

using namespace ghostlab;
using namespace ghostlab::io;

namespace {

/// An n-point xyz float cloud; the first point's x carries a tag so frames can be told apart.
struct TaggedCloud {
  std::vector<std::uint8_t> bytes;
  CloudView view;
  TaggedCloud(std::size_t n, float tag) {
    view.width = std::uint32_t(n);
    view.pointStep = 12;
    view.rowStep = std::uint32_t(12 * n);
    view.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
    bytes.assign(12 * n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const float x = i == 0 ? tag : 1.0f;
      std::memcpy(bytes.data() + 12 * i, &x, 4);
    }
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

}  // namespace

TEST(RosLiveIngest, OutOfOrderCloudsAreReorderedWithinTheWindow) {
  LiveIngest in({0.5, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  // Stamps 1, 3, 2 arrive at wall times 0.0, 0.1, 0.2.
  in.onCloud(r, 1001.0, "robot1/base_link", TaggedCloud(3, 1).view, 0.0);
  in.onCloud(r, 1003.0, "robot1/base_link", TaggedCloud(3, 3).view, 0.1);
  in.onCloud(r, 1002.0, "robot1/base_link", TaggedCloud(3, 2).view, 0.2);
  in.tick(0.3);
  EXPECT_TRUE(popAll(in).empty());  // all still inside the 0.5 s window
  in.tick(0.55);  // the oldest arrival is due: releases in stamp order while any is due
  auto got = popAll(in);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FLOAT_EQ(got[0].points.xyz[0], 1.0f);
  in.tick(0.7);
  got = popAll(in);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_FLOAT_EQ(got[0].points.xyz[0], 2.0f);
  EXPECT_FLOAT_EQ(got[1].points.xyz[0], 3.0f);
  EXPECT_NEAR(got[0].meta.stamp, 1.0, 1e-9);  // session time from the first stamp
  EXPECT_EQ(in.faults().reordered, 1u);
  EXPECT_EQ(in.faults().late, 0u);
  EXPECT_EQ(in.releasedFrames(), 3u);
  EXPECT_EQ(in.releasedPoints(), 9u);
}

TEST(RosLiveIngest, CloudsLaterThanTheWindowAreCountedAndDroppedNothingFusedIsLost) {
  LiveIngest in({0.2, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  in.onCloud(r, 10.0, "", TaggedCloud(4, 10).view, 0.0);
  in.onCloud(r, 11.0, "", TaggedCloud(4, 11).view, 0.1);
  in.tick(0.5);
  Session s;
  auto drain = [&] {
    FrameData f;
    PoseSource how;
    while (in.pop(f, how)) {
      s.robots = in.robots();
      s.append(std::move(f), how);
    }
  };
  drain();
  ASSERT_EQ(s.frames().size(), 2u);
  in.onCloud(r, 10.5, "", TaggedCloud(4, 10.5f).view, 0.6);  // older than a released cloud
  in.onCloud(r, 12.0, "", TaggedCloud(4, 12).view, 0.7);
  in.tick(1.0);
  drain();
  EXPECT_EQ(in.faults().late, 1u);
  EXPECT_EQ(in.status(1.0)[0].late, 1u);
  ASSERT_EQ(s.frames().size(), 3u);
  EXPECT_EQ(s.pointCount(), 12u);
  EXPECT_FLOAT_EQ(s.cloud().xyz[0], 10.0f);  // what was fused before is untouched
  EXPECT_FLOAT_EQ(s.cloud().xyz[3 * 8], 12.0f);
}

TEST(RosLiveIngest, MalformedCloudsAreCountedByKindAndSkipped) {
  LiveIngest in({0.0, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  TaggedCloud noZ(2, 1);
  noZ.view.fields.pop_back();
  TaggedCloud badStep(2, 1);
  badStep.view.pointStep = 8;
  badStep.view.rowStep = 16;
  badStep.view.dataSize = 16;
  TaggedCloud shortData(2, 1);
  shortData.view.dataSize = 20;
  TaggedCloud bigEndian(2, 1);
  bigEndian.view.bigEndian = true;
  in.onCloud(r, 1.0, "", noZ.view, 0.0);
  in.onCloud(r, 2.0, "", badStep.view, 0.0);
  in.onCloud(r, 3.0, "", shortData.view, 0.0);
  in.onCloud(r, 4.0, "", shortData.view, 0.0);
  in.onCloud(r, 5.0, "", bigEndian.view, 0.0);
  in.onCloud(r, 6.0, "", TaggedCloud(2, 6).view, 0.0);
  in.tick(0.01);
  const LiveFaults f = in.faults();
  EXPECT_EQ(f.malformed.at(CloudFault::MissingField), 1u);
  EXPECT_EQ(f.malformed.at(CloudFault::BadPointStep), 1u);
  EXPECT_EQ(f.malformed.at(CloudFault::SizeMismatch), 2u);
  EXPECT_EQ(f.malformed.at(CloudFault::BigEndian), 1u);
  EXPECT_EQ(f.totalMalformed(), 5u);
  EXPECT_EQ(in.status(0.01)[0].malformed, 5u);
  const auto got = popAll(in);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_FLOAT_EQ(got[0].points.xyz[0], 6.0f);
}

TEST(RosLiveIngest, SilentRobotGoesStaleAndItsReturnCountsAReconnect) {
  LiveIngest in({0.0, 2.0, 2.0});
  const int a = in.addRobot("robot1");
  const int b = in.addRobot("robot2");
  in.onCloud(a, 100.0, "", TaggedCloud(1, 1).view, 0.0);
  in.onCloud(b, 100.0, "", TaggedCloud(1, 1).view, 0.0);
  in.tick(1.0);
  in.onCloud(b, 101.0, "", TaggedCloud(1, 1).view, 1.5);
  in.tick(2.5);  // robot1 silent for 2.5 s > 2 s; robot2 for 1 s
  auto st = in.status(2.5);
  EXPECT_TRUE(st[0].stale);
  EXPECT_FALSE(st[1].stale);
  EXPECT_NEAR(st[0].lastSeenAgo, 2.5, 1e-12);
  EXPECT_EQ(st[0].staleEvents, 1u);
  in.tick(3.0);
  EXPECT_EQ(in.status(3.0)[0].staleEvents, 1u);  // counted once per silence
  // robot1 comes back (restarted: its stamps begin again earlier) and is not refused as late.
  in.onCloud(a, 50.0, "", TaggedCloud(1, 5).view, 3.2);
  in.tick(3.3);
  st = in.status(3.3);
  EXPECT_FALSE(st[0].stale);
  EXPECT_EQ(st[0].reconnects, 1u);
  EXPECT_EQ(st[0].late, 0u);
  EXPECT_EQ(st[0].frames, 2u);
  EXPECT_EQ(in.faults().staleEvents, 1u);
  EXPECT_EQ(in.faults().reconnects, 1u);
}

TEST(RosLiveIngest, PoseIsInterpolatedAtTheCloudStampAndMountComesFromTf) {
  LiveIngest in({0.1, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(0.2, 0, 0.3);
  in.onTransform("robot1/base_link", "robot1/laser", mount);
  in.onPose(r, LiveIngest::PoseKind::Odometry, at(10.0, 0.0), 0.0);
  in.onPose(r, LiveIngest::PoseKind::Odometry, at(11.0, 2.0), 0.0);
  in.onPose(r, LiveIngest::PoseKind::Truth, at(10.0, 0.1), 0.0);
  in.onPose(r, LiveIngest::PoseKind::Truth, at(11.0, 2.1), 0.0);
  in.onCloud(r, 10.25, "robot1/laser", TaggedCloud(2, 1).view, 0.0);
  in.tick(0.2);
  FrameData f;
  PoseSource how;
  ASSERT_TRUE(in.pop(f, how));
  EXPECT_EQ(how, PoseSource::Filter);  // odometry only: the session's Kalman filter runs
  EXPECT_NEAR(f.meta.odometry.x, 0.5, 1e-12);
  ASSERT_TRUE(f.meta.truth.has_value());
  EXPECT_NEAR(f.meta.truth->x, 0.6, 1e-12);
  const auto robots = in.robots();
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_TRUE(robots[0].mount.translation().isApprox(Eigen::Vector3d(0.2, 0, 0.3)));
  // With an estimate topic the pose is taken as given.
  in.onPose(r, LiveIngest::PoseKind::Estimate, at(10.0, 5.0), 0.3);
  in.onPose(r, LiveIngest::PoseKind::Estimate, at(11.0, 6.0), 0.3);
  in.onCloud(r, 10.5, "robot1/laser", TaggedCloud(2, 1).view, 0.3);
  in.tick(0.5);
  ASSERT_TRUE(in.pop(f, how));
  EXPECT_EQ(how, PoseSource::AsGiven);
  EXPECT_NEAR(f.meta.estimate.x, 5.5, 1e-12);
  EXPECT_NEAR(f.meta.sensorPose.translation().x(), 5.7, 1e-12);
  EXPECT_NEAR(f.meta.sensorPose.translation().z(), 0.3, 1e-12);
}

TEST(RosLiveIngest, RobotsJoinWhenTheirFirstFrameIsReleasedAndMasterLossIsCounted) {
  LiveIngest in({0.0, 10.0, 2.0});
  const int a = in.addRobot("robot1");
  const int b = in.addRobot("robot2");
  in.onCloud(b, 5.0, "", TaggedCloud(1, 1).view, 0.0);
  in.tick(0.0);
  auto robots = in.robots();
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_EQ(robots[0].name, "robot2");
  EXPECT_EQ(robots[0].id, 0);
  in.onCloud(a, 5.5, "", TaggedCloud(1, 1).view, 0.1);
  in.tick(0.1);
  robots = in.robots();
  ASSERT_EQ(robots.size(), 2u);
  EXPECT_EQ(robots[1].name, "robot1");
  FrameData f;
  PoseSource how;
  ASSERT_TRUE(in.pop(f, how));
  EXPECT_EQ(f.meta.robot, 0);
  ASSERT_TRUE(in.pop(f, how));
  EXPECT_EQ(f.meta.robot, 1);
  in.noteMasterLost();
  in.noteMasterBack();
  EXPECT_EQ(in.faults().masterLost, 1u);
  EXPECT_EQ(in.faults().masterReconnects, 1u);
  const auto st = in.status(0.1);
  EXPECT_TRUE(st[0].joined);
  EXPECT_NEAR(st[1].rateHz, 0.5, 1e-12);  // one cloud in the 2 s rate window
}

TEST(RosLiveIngest, WithoutAnOdometryTopicTheTfToTheBodyIsItsDeadReckoning) {
  LiveIngest in({0.1, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  for (int k = 0; k <= 10; ++k) {  // robot1/odom -> robot1/base_link on /tf, +x at 2 m/s from t = 10
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation().x() = 0.2 * k;
    in.onTransform("robot1/odom", "robot1/base_link", t, true, 10.0 + 0.1 * k);
  }
  Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();
  fixed.translation().x() = 9.0;  // a static transform to the body is no motion
  in.onTransform("robot1/base_footprint", "robot1/base_link", fixed, false);
  in.onCloud(r, 10.25, "robot1/base_link", TaggedCloud(2, 1).view, 0.0);
  in.tick(0.2);
  FrameData f;
  PoseSource how;
  ASSERT_TRUE(in.pop(f, how));
  EXPECT_EQ(how, PoseSource::Filter);  // dead reckoning: the session's Kalman filter runs on it
  EXPECT_NEAR(f.meta.odometry.x, 0.5, 1e-12);
}

// Stamps that jump by hours (a corrupted header, a clock reset): refused and counted, the
// stream around them untouched (nothing "late", the time line unstretched); three that agree
// are a new time base; an odometry sample that jumps places nothing.
constexpr double kHours3 = 3 * 3600.0;

TEST(LiveIngestStampJumps, AStampHoursAwayIsRefusedAndTheStreamGoesOn) {
  LiveIngest in({0.05, 10.0, 2.0});
  const int r = in.addRobot("robot1");
  for (int i = 0; i <= 20; ++i) in.onPose(r, LiveIngest::PoseKind::Odometry, at(1000.0 + 0.1 * i, 0.1 * i), 0.05 * i);
  double now = 0;
  for (int i = 0; i < 10; ++i) {
    double stamp = 1000.0 + 0.1 * i;
    if (i == 3) stamp += kHours3;  // forward by hours
    if (i == 6) stamp -= kHours3;  // and back
    in.onCloud(r, stamp, "robot1/base_link", TaggedCloud(2, float(i)).view, now);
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
    in.onCloud(r, stamp, "robot1/base_link", TaggedCloud(2, float(i)).view, now);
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
  in.onCloud(r, 1001.0, "robot1/base_link", TaggedCloud(2, 1).view, 0.0);
  in.flush();
  const auto frames = popAll(in);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_NEAR(frames[0].meta.odometry.x, 1.0, 1e-6);  // halfway between the two real samples
  EXPECT_EQ(in.faults().stampJumps, 1u);
}
