// A fused point's frame comes from the frames' ranges (the cloud keeps no per-point frame
// index): exact for every point, empty frames included, and an error past the end.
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

}  // namespace
}  // namespace ghostlab
