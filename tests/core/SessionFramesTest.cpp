// A fused point's frame comes from the frames' ranges (the cloud keeps no per-point frame
// index): exact for every point, empty frames included, and an error past the end. The
// cloud stores intensity only from the first frame that has one.
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "core/model/Session.h"

namespace ghostlab {
namespace {

/// Two robots; frames of 3, 0, 2, 0, 0 and 4 points, alternating robots.
Session framedSession() {
  Session s;
  for (int r = 0; r < 2; ++r) {
    Robot robot;
    robot.id = r;
    robot.name = r == 0 ? "a" : "b";
    s.robots.push_back(robot);
  }
  const std::vector<std::size_t> counts{3, 0, 2, 0, 0, 4};
  for (std::size_t f = 0; f < counts.size(); ++f) {
    FrameData d;
    d.meta.robot = int(f % 2);
    d.meta.stamp = double(f);
    for (std::size_t i = 0; i < counts[f]; ++i) d.points.xyz.insert(d.points.xyz.end(), {float(f), float(i), 0.5f});
    s.append(std::move(d), PoseSource::AsGiven);
  }
  return s;
}

TEST(SessionFrames, EveryPointKnowsItsFrameAndRobot) {
  const Session s = framedSession();
  ASSERT_EQ(s.pointCount(), 9u);
  const std::vector<std::size_t> frameOf{0, 0, 0, 2, 2, 5, 5, 5, 5};
  for (std::size_t i = 0; i < s.pointCount(); ++i) {
    EXPECT_EQ(s.frameOfPoint(i), frameOf[i]) << i;
    EXPECT_EQ(s.robotOfPoint(i).id, int(frameOf[i] % 2)) << i;
    EXPECT_EQ(s.cloud().xyz[3 * i], float(frameOf[i])) << i;  // the point is the frame's
  }
}

TEST(SessionFrames, APointPastTheEndIsAnError) {
  const Session s = framedSession();
  EXPECT_THROW(s.frameOfPoint(9), std::out_of_range);
  EXPECT_THROW(Session().frameOfPoint(0), std::out_of_range);
}

TEST(SessionFrames, IntensityIsStoredFromTheFirstFrameThatHasOne) {
  Session s = framedSession();  // no intensity in any frame
  EXPECT_TRUE(s.cloud().intensity.empty());
  EXPECT_EQ(s.cloud().intensityAt(4), 0.0f);
  FrameData zeros;  // an intensity of 0 everywhere is none
  zeros.meta.robot = 0;
  zeros.points.xyz = {1, 1, 1, 2, 2, 2};
  zeros.points.intensity = {0, 0};
  s.append(std::move(zeros), PoseSource::AsGiven);
  EXPECT_TRUE(s.cloud().intensity.empty());
  FrameData lit;
  lit.meta.robot = 1;
  lit.points.xyz = {3, 3, 3, 4, 4, 4, 5, 5, 5};
  lit.points.intensity = {0.25f, 0.0f, 1.0f};
  s.append(std::move(lit), PoseSource::AsGiven);
  ASSERT_EQ(s.cloud().intensity.size(), s.pointCount());  // from here on: one a point
  for (std::size_t i = 0; i < 11; ++i) EXPECT_EQ(s.cloud().intensityAt(i), 0.0f) << i;
  EXPECT_EQ(s.cloud().intensityAt(11), 0.25f);
  EXPECT_EQ(s.cloud().intensityAt(13), 1.0f);
  FrameData dark;  // a later frame without one: 0s
  dark.meta.robot = 0;
  dark.points.xyz = {6, 6, 6};
  s.append(std::move(dark), PoseSource::AsGiven);
  ASSERT_EQ(s.cloud().intensity.size(), s.pointCount());
  EXPECT_EQ(s.cloud().intensityAt(14), 0.0f);
}

}  // namespace
}  // namespace ghostlab
