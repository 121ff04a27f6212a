// core/model/PoseError (kept with the io tests, whose suite owns it).
#include "core/model/PoseError.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ghostlab {
namespace {

FrameData frame(int robot, double t, Pose2 truth, Pose2 odom, Pose2 est) {
  FrameData d;
  d.meta.robot = robot;
  d.meta.stamp = t;
  d.meta.truth = truth;
  d.meta.odometry = odom;
  d.meta.estimate = est;
  d.points.xyz = {0, 0, 0};
  return d;
}

TEST(PoseError, HandComputedPerRobotAndOverall) {
  Session s;
  s.robots.resize(2);
  s.robots[1].id = 1;
  // Robot 0: odometry off by 3-4-5 (5 m) and by 0 m; heading off by 10 deg and by 350 deg (= 10 deg).
  const double deg = M_PI / 180.0;
  s.append(frame(0, 0, {0, 0, 0}, {3, 4, 10 * deg}, {0.3, 0.4, 1 * deg}), PoseSource::AsGiven);
  s.append(frame(0, 1, {1, 1, 0}, {1, 1, -350 * deg}, {1, 1, 0}), PoseSource::AsGiven);
  // Robot 1: one frame, odometry 1 m off, estimate exact; one frame without truth (ignored).
  s.append(frame(1, 0, {2, 2, M_PI}, {3, 2, -M_PI + 2 * deg}, {2, 2, M_PI}), PoseSource::AsGiven);
  FrameData noTruth = frame(1, 1, {0, 0, 0}, {9, 9, 0}, {9, 9, 0});
  noTruth.meta.truth.reset();
  s.append(std::move(noTruth), PoseSource::AsGiven);

  const PoseErrorReport r = poseError(s);
  ASSERT_TRUE(r.known());
  ASSERT_EQ(r.robots.size(), 2u);
  EXPECT_EQ(r.robots[0].odometry.frames, 2u);
  EXPECT_NEAR(r.robots[0].odometry.meanPosition, 2.5, 1e-12);
  EXPECT_NEAR(r.robots[0].odometry.rmsPosition, std::sqrt(12.5), 1e-12);
  EXPECT_NEAR(r.robots[0].odometry.meanHeadingDeg, 10.0, 1e-9);
  EXPECT_NEAR(r.robots[0].estimate.meanPosition, 0.25, 1e-12);
  EXPECT_NEAR(r.robots[0].estimate.meanHeadingDeg, 0.5, 1e-9);
  EXPECT_EQ(r.robots[1].odometry.frames, 1u);
  EXPECT_NEAR(r.robots[1].odometry.meanPosition, 1.0, 1e-12);
  EXPECT_NEAR(r.robots[1].odometry.meanHeadingDeg, 2.0, 1e-9);  // across the +-180 deg seam
  EXPECT_NEAR(r.robots[1].estimate.meanPosition, 0.0, 1e-12);
  EXPECT_EQ(r.odometry.frames, 3u);
  EXPECT_NEAR(r.odometry.meanPosition, 6.0 / 3.0, 1e-12);
  EXPECT_NEAR(r.odometry.rmsPosition, std::sqrt(26.0 / 3.0), 1e-12);
  EXPECT_NEAR(r.odometry.meanHeadingDeg, 22.0 / 3.0, 1e-9);
  EXPECT_NEAR(r.estimate.meanPosition, 0.5 / 3.0, 1e-12);
}

TEST(PoseError, UnknownWithoutTruth) {
  Session s;
  s.robots.resize(1);
  FrameData d = frame(0, 0, {0, 0, 0}, {1, 0, 0}, {1, 0, 0});
  d.meta.truth.reset();
  s.append(std::move(d), PoseSource::AsGiven);
  const PoseErrorReport r = poseError(s);
  EXPECT_FALSE(r.known());
  EXPECT_EQ(r.robots[0].odometry.frames, 0u);
}

}  // namespace
}  // namespace ghostlab
