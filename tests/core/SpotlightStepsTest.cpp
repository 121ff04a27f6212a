// The automatic spotlight construction shown step by step: its slices, the distant points
// chosen, and the boxes, on a hand-built room.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/analysis/SpotlightSteps.h"
#include "core/filters/SpotlightBuilder.h"
#include "FilterTestData.h"

using namespace ghostlab;
using Eigen::Vector3f;

namespace {
// A 4 x 4 x 3 m room sampled every 5 cm on its six faces, one robot, sensor at (1.5, 2, 1).
Session room() {
  std::vector<Vector3f> pts;
  const float X = 4, Y = 4, Z = 3, h = 0.05f;
  for (int i = 0; i <= 80; ++i)
    for (int j = 0; j <= 80; ++j) {
      pts.emplace_back(float(i) * h, float(j) * h, 0.0f);
      pts.emplace_back(float(i) * h, float(j) * h, Z);
    }
  for (int i = 0; i <= 80; ++i)
    for (int k = 0; k <= 60; ++k) {
      const float a = float(i) * h, c = float(k) * h;
      pts.emplace_back(a, 0.0f, c);
      pts.emplace_back(a, Y, c);
      pts.emplace_back(0.0f, a, c);
      pts.emplace_back(X, a, c);
    }
  Session s = test::teamOf(1);
  test::addFrame(s, 0, 0.0, Pose2{1.5, 2, 0}, Eigen::Vector3d(1.5, 2, 1.0), pts);
  return s;
}
bool sameBoxes(const std::vector<Eigen::AlignedBox3f>& a, const std::vector<Eigen::AlignedBox3f>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].min() != b[i].min() || a[i].max() != b[i].max()) return false;
  return true;
}
}  // namespace

TEST(SpotlightSteps, OneStepPerSliceWithItsDistantPointsAndBox) {
  const Session s = room();
  SpotlightParams p;  // n = 4, 30 deg, 0.2 m, d = 20 %
  const SpotlightSteps steps = SpotlightSteps::build(s, p);
  // One robot, one frame: 4 horizontal slices and 4 vertical slabs (down and up wedges).
  ASSERT_EQ(steps.stepCount(), 12u);
  EXPECT_EQ(steps.step(0).kind, SpotlightSlice::Kind::Horizontal);
  EXPECT_EQ(steps.step(1).kind, SpotlightSlice::Kind::Down);
  EXPECT_EQ(steps.step(2).kind, SpotlightSlice::Kind::Up);
  EXPECT_EQ(steps.step(3).index, 1);
  const FusedCloud& cloud = s.cloud();
  std::size_t withBox = 0;
  for (std::size_t i = 0; i < steps.stepCount(); ++i) {
    const SpotlightSlice& sl = steps.step(i);
    EXPECT_EQ(sl.centre, Vector3f(1.5f, 2, 1));
    ASSERT_GE(sl.points.size(), 8u) << i;
    ASSERT_TRUE(sl.hasBox) << i;
    ++withBox;
    // d = 20 % of the slice's points, rounded up, and at least the builder's 8.
    EXPECT_EQ(sl.distant.size(), std::max<std::size_t>(8, std::size_t(std::ceil(0.2 * double(sl.points.size())))))
        << i;
    // They are the most distant: none of the others is farther than the nearest of them.
    auto dist = [&](std::uint32_t k) {
      const Vector3f v = cloud.point(k) - sl.centre;
      return sl.kind == SpotlightSlice::Kind::Horizontal ? v.head<2>().norm() : v.norm();
    };
    const std::set<std::uint32_t> chosen(sl.distant.begin(), sl.distant.end());
    float nearestChosen = 1e9f, farthestOther = 0;
    for (std::uint32_t k : sl.points) {
      if (chosen.count(k)) nearestChosen = std::min(nearestChosen, dist(k));
      else farthestOther = std::max(farthestOther, dist(k));
    }
    EXPECT_LE(farthestOther, nearestChosen) << i;
    // The step's box holds at least 90 % of its distant points (5th..95th percentile).
    std::size_t inside = 0;
    for (std::uint32_t k : sl.distant) inside += sl.box.contains(cloud.point(k));
    EXPECT_GE(double(inside), 0.9 * double(sl.distant.size())) << i;
  }
  EXPECT_EQ(steps.boxesThrough(steps.stepCount() - 1).size(), withBox);
  EXPECT_EQ(steps.boxesThrough(2).size(), 3u);
  // The first horizontal slice looks along +x: its box is the wall x = 4.
  const Eigen::AlignedBox3f& b0 = steps.step(0).box;
  EXPECT_NEAR(b0.min().x(), 4.0f - p.padding, 1e-4f);
  EXPECT_NEAR(b0.max().x(), 4.0f + p.padding, 1e-4f);
  EXPECT_EQ(steps.describe(0).rfind("robot 0 frame 0: horizontal slice 1 of 4, ", 0), 0u) << steps.describe(0);
  EXPECT_NE(steps.describe(0).find("most distant, box x [3.95, 4.05]"), std::string::npos) << steps.describe(0);
  // The result is what the filter builds without a trace: the room's six faces.
  EXPECT_TRUE(sameBoxes(steps.result(), buildSpotlights(s, p)));
  EXPECT_EQ(steps.result().size(), 6u);
  EXPECT_TRUE(sameBoxes(steps.toSet().boxes(), steps.result()));
}

TEST(SpotlightSteps, ParametersChangeTheSlices) {
  const Session s = room();
  SpotlightParams p;
  p.slices = 2;
  p.distantFraction = 0.5f;
  const SpotlightSteps steps = SpotlightSteps::build(s, p);
  ASSERT_EQ(steps.stepCount(), 6u);
  for (std::size_t i = 0; i < steps.stepCount(); ++i)
    EXPECT_EQ(steps.step(i).distant.size(),
              std::max<std::size_t>(8, std::size_t(std::ceil(0.5 * double(steps.step(i).points.size())))));
  p.distantFraction = 0.0f;
  EXPECT_THROW(SpotlightSteps::build(s, p), std::invalid_argument);
}
