// The robot-body filter's block loop: frames longer than a block, several team-mates and an
// active mask give the same answer as the box rules point by point.
#include <gtest/gtest.h>

#include <cmath>

#include "FilterTestData.h"
#include "core/filters/BodyFilter.h"

using namespace ghostlab;
using Eigen::Vector3f;

TEST(BodyFilter, BlocksAndMatesAgreeWithThePerPointRule) {
  Session s = test::teamOf(3);
  std::vector<Vector3f> pts;  // 30 x 30 x 12 = 10800 points around both mates
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      for (int k = 0; k < 12; ++k)
        pts.emplace_back(1.5f + 0.0437f * float(i), -0.6f + 0.0437f * float(j), 0.0137f + 0.0731f * float(k));
  test::addFrame(s, 0, 0.0, Pose2{0, 0, 0}, Eigen::Vector3d(0, 0, 0.5), pts);
  const double q = M_PI / 2;
  test::addFrame(s, 1, 0.0, Pose2{2, 0, q}, Eigen::Vector3d(2, 0, 0.5), {{5.0f, 5.0f, 1.0f}});
  test::addFrame(s, 2, 0.0, Pose2{2.6, 0.4, 0}, Eigen::Vector3d(2.6, 0.4, 0.5), {{5.0f, 5.0f, 1.0f}});
  Mask active(s.pointCount(), 1);
  for (std::size_t i = 0; i < active.size(); i += 3) active[i] = 0;
  const Mask m = BodyFilter().runOn(s, &active, nullptr);
  // Default body 0.5 x 0.5 x 0.3, margin 0.05: body |dx|, |dy| <= 0.3, z in [0.03, 0.35];
  // mast |dx|, |dy| <= 0.06 + 0.05 = 0.11 up to 0.3 + 0.35 + 0.1 + 0.05 = 0.8 (both mates
  // are axis-aligned, so the heading does not matter for these square boxes).
  auto inMate = [](const Vector3f& p, float x, float y) {
    const float dx = std::abs(p.x() - x), dy = std::abs(p.y() - y);
    const bool body = dx <= 0.3f && dy <= 0.3f && p.z() >= 0.03f && p.z() <= 0.35f;
    const bool mast = dx <= 0.11f && dy <= 0.11f && p.z() >= 0.03f && p.z() <= 0.8f;
    return body || mast;
  };
  std::size_t removed = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const bool inside = inMate(pts[i], 2.0f, 0.0f) || inMate(pts[i], 2.6f, 0.4f);
    const std::uint8_t want = active[i] && !inside;
    ASSERT_EQ(m[i], want) << i;
    removed += active[i] && inside;
  }
  EXPECT_GT(removed, 300u);
}
