// Map-based filters (frequency, visibility, occupancy) on hand-built clouds.
#include <gtest/gtest.h>

#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/VisibilityFilter.h"
#include "FilterTestData.h"

using namespace ghostlab;
using Eigen::Vector3f;

TEST(FrequencyFilter, RemovesPointsInSparseVoxels) {
  // 100 voxels (1 m) with 10 points each and 3 voxels with a single point.
  std::vector<Vector3f> pts;
  for (int x = 0; x < 10; ++x)
    for (int y = 0; y < 10; ++y)
      for (int k = 0; k < 10; ++k) pts.emplace_back(x + 0.05f + 0.09f * k, y + 0.5f, 0.5f);
  pts.emplace_back(0.5f, 0.5f, 2.5f);
  pts.emplace_back(4.5f, 4.5f, 2.5f);
  pts.emplace_back(9.5f, 9.5f, 2.5f);
  const Session s = test::cloudOf(pts);
  FrequencyFilter f({1.0f, 0.5f});
  // mean = 1003/103 = 9.738, sd = 1.513, cut = 8.98: the 3 singletons go.
  const Mask m = f.run(s);
  ASSERT_EQ(m.size(), 1003u);
  std::size_t removed = 0;
  for (std::size_t i = 0; i < m.size(); ++i) removed += m[i] == 0;
  EXPECT_EQ(removed, 3u);
  EXPECT_EQ(m[1000], 0);
  EXPECT_EQ(m[1001], 0);
  EXPECT_EQ(m[1002], 0);
  // k large enough that mu - k sigma < 1: nothing goes.
  f.params.k = 6.0f;
  const Mask none = f.run(s);
  EXPECT_EQ(std::count(none.begin(), none.end(), 0), 0);
}

TEST(FrequencyFilter, InactivePointsDoNotCount) {
  std::vector<Vector3f> pts = {{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {1.5f, 0.5f, 0.5f}};
  const Session s = test::cloudOf(pts);
  FrequencyFilter f({1.0f, 0.5f});
  // Counts 3 and 1: mean 2, sd 1, cut 1.5 -> the lone point goes.
  Mask all = f.run(s);
  EXPECT_EQ(all, (Mask{1, 1, 1, 0}));
  // With two of the three inactive: counts 1 and 1, sd 0, cut 1 -> both active points stay.
  const Mask active{1, 0, 0, 1};
  EXPECT_EQ(f.runOn(s, &active, nullptr), (Mask{1, 0, 0, 1}));
}

TEST(VisibilityFilter, LiteralRuleRemovesAnythingAboveAnOccupiedVoxel) {
  std::vector<Vector3f> pts = {
      {0.05f, 0.05f, 0.05f},  // floor, column (0,0)
      {0.05f, 0.05f, 0.95f},  // above it: removed
      {0.05f, 0.05f, 0.15f},  // directly above the floor voxel: removed
      {0.55f, 0.05f, 0.95f},  // another column, nothing below: kept
      {0.55f, 0.05f, 0.05f + 0.9f + 0.1f}};  // same column, above the kept point: removed
  const Session s = test::cloudOf(pts);
  VisibilityFilter f;
  f.params.resolution = 0.1f;
  EXPECT_EQ(f.run(s), (Mask{1, 0, 0, 1, 0}));
  // A band: only voxels 0.3 m to 0.5 m below count (gap 0.3, depth 0.2): the point at 0.95
  // has its floor 0.9 m below, out of the band; the one at 0.15 is right above (in the gap).
  f.params.gap = 0.3f;
  f.params.depth = 0.2f;
  EXPECT_EQ(f.run(s), (Mask{1, 1, 1, 1, 1}));
  f.params.gap = 0.0f;
  f.params.depth = 0.1f;  // only the voxel directly below
  EXPECT_EQ(f.run(s), (Mask{1, 1, 0, 1, 0}));
}

TEST(VisibilityFilter, MinCountIgnoresSparseVoxelsBelow) {
  std::vector<Vector3f> pts = {{0.05f, 0.05f, 0.05f}, {0.05f, 0.05f, 0.55f}, {0.05f, 0.05f, 0.55f}, {0.05f, 0.05f, 0.95f}};
  const Session s = test::cloudOf(pts);
  VisibilityFilter f;
  f.params.minCount = 2;
  // Only the voxel at 0.5 m holds 2 points: the point at 0.95 goes, the others stay.
  EXPECT_EQ(f.run(s), (Mask{1, 1, 1, 0}));
}

TEST(OccupancyFilter, CarvesWhatLaterRaysSeeThrough) {
  // A wall at x = 3 seen from the origin in 6 frames; in the first frame a team-mate stood
  // at x = 1.5 (a 3 x 3 patch of points) in front of the wall.
  Session s = test::teamOf(2);
  std::vector<Vector3f> wall;
  for (int j = -10; j <= 10; ++j)
    for (int k = -10; k <= 10; ++k) wall.emplace_back(3.0f, 0.02f * float(j) + 0.001f, 1.0f + 0.02f * float(k) + 0.001f);
  std::vector<Vector3f> first = wall;
  std::vector<Vector3f> ghost;
  for (int j = -1; j <= 1; ++j)
    for (int k = -1; k <= 1; ++k) ghost.emplace_back(1.5f, 0.03f * float(j) + 0.001f, 1.0f + 0.03f * float(k) + 0.001f);
  first.insert(first.end(), ghost.begin(), ghost.end());
  const Eigen::Vector3d origin(0.0, 0.001, 1.001);
  test::addFrame(s, 0, 0.0, Pose2{}, origin, first);
  for (int f = 1; f < 6; ++f) test::addFrame(s, 0, double(f), Pose2{}, origin, wall);
  OccupancyFilter filter;
  filter.params.resolution = 0.05f;
  const Mask m = filter.run(s);
  // Frame 0: the wall points (441) then the 9 ghost points.
  for (std::size_t i = 441; i < 450; ++i) EXPECT_EQ(m[i], 0) << i;
  std::size_t wallRemoved = 0;
  for (std::size_t i = 0; i < m.size(); ++i)
    if (i < 441 || i >= 450) wallRemoved += m[i] == 0;
  EXPECT_EQ(wallRemoved, 0u);
}

TEST(OccupancyFilter, GrazingRaysDoNotCarveTheFloor) {
  // A floor seen from 0.4 m up out to 4 m (down to 5.7 deg), every frame the same: nothing moves.
  Session s = test::teamOf(1);
  std::vector<Vector3f> floor;
  for (int i = 1; i <= 80; ++i)
    for (int j = -20; j <= 20; ++j) floor.emplace_back(0.05f * float(i), 0.05f * float(j) + 0.01f, 0.0f);
  for (int f = 0; f < 3; ++f) test::addFrame(s, 0, double(f), Pose2{}, Eigen::Vector3d(0.0, 0.01, 0.4), floor);
  OccupancyFilter filter;
  const Mask m = filter.run(s);
  EXPECT_EQ(std::count(m.begin(), m.end(), 0), 0);
}

TEST(MapFilters, RejectBadParameters) {
  const Session s = test::cloudOf({{0, 0, 0}});
  EXPECT_THROW(FrequencyFilter({0.0f, 1.0f}).run(s), std::invalid_argument);
  EXPECT_THROW(FrequencyFilter({0.1f, -1.0f}).run(s), std::invalid_argument);
  VisibilityFilter v;
  v.params.minCount = 0;
  EXPECT_THROW(v.run(s), std::invalid_argument);
  OccupancyFilter o;
  o.params.miss = 0.5f;
  EXPECT_THROW(o.run(s), std::invalid_argument);
}
