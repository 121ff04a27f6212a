// Picking the line under the pointer (core/select/SegmentPick): distances to a segment's
// interior and to its ends, the nearest of overlapping candidates, the reach, a point-like
// segment.
#include <gtest/gtest.h>

#include "core/select/SegmentPick.h"

using namespace ghostlab;

TEST(SegmentPick, DistanceIsToTheInteriorOrTheNearerEnd) {
  const ScreenSegment s{{0, 0}, {10, 0}};
  EXPECT_FLOAT_EQ(distanceToSegment({5, 3}, s), 3.0f);    // over the interior: perpendicular
  EXPECT_FLOAT_EQ(distanceToSegment({-3, 4}, s), 5.0f);   // before a: to a
  EXPECT_FLOAT_EQ(distanceToSegment({13, -4}, s), 5.0f);  // past b: to b
  EXPECT_FLOAT_EQ(distanceToSegment({2, 0}, s), 0.0f);
  EXPECT_FLOAT_EQ(distanceToSegment({3, 4}, ScreenSegment{{0, 0}, {0, 0}}), 5.0f);  // a point
}

TEST(SegmentPick, NearestWithinReachOrNothing) {
  // Two parallel lines 4 px apart and a diagonal one crossing them.
  const std::vector<ScreenSegment> segs{{{0, 0}, {100, 0}}, {{0, 4}, {100, 4}}, {{50, -50}, {60, 50}}};
  EXPECT_EQ(nearestSegment({30, 1}, segs, 5), std::optional<std::size_t>(0));
  EXPECT_EQ(nearestSegment({30, 3}, segs, 5), std::optional<std::size_t>(1));
  EXPECT_EQ(nearestSegment({30, 2}, segs, 5), std::optional<std::size_t>(0));  // a tie: the first
  EXPECT_EQ(nearestSegment({55.5f, 1}, segs, 5), std::optional<std::size_t>(2));
  EXPECT_EQ(nearestSegment({30, 10}, segs, 5), std::nullopt);  // 6 px from the nearer line
  EXPECT_EQ(nearestSegment({30, 10}, segs, 6), std::optional<std::size_t>(1));
  EXPECT_EQ(nearestSegment({30, 10}, {}, 100), std::nullopt);
}
