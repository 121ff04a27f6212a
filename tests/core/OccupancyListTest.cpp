#include <gtest/gtest.h>

#include <set>
#include <tuple>

#include "core/mapping/OccupancyList.h"
#include "core/mapping/VoxelRay.h"

using namespace ghostlab;

TEST(VoxelRay, AxisAlignedRayVisitsEveryCellBeforeTheEnd) {
  std::vector<VoxelKey> seen;
  const VoxelKey end = traverseRay({0.05f, 0.05f, 0.05f}, {0.55f, 0.05f, 0.05f}, 0.1f,
                                   [&](const VoxelKey& k) { seen.push_back(k); });
  EXPECT_EQ(end, (VoxelKey{5, 0, 0}));
  ASSERT_EQ(seen.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(seen[std::size_t(i)], (VoxelKey{i, 0, 0}));
}

TEST(VoxelRay, DiagonalRayStepsOneFaceAtATime) {
  std::vector<VoxelKey> seen;
  traverseRay({0.05f, 0.05f, 0.05f}, {0.35f, 0.25f, 0.05f}, 0.1f,
              [&](const VoxelKey& k) { seen.push_back(k); });
  ASSERT_FALSE(seen.empty());
  EXPECT_EQ(seen.front(), (VoxelKey{0, 0, 0}));
  for (std::size_t i = 1; i < seen.size(); ++i) {
    const int d = std::abs(seen[i].x - seen[i - 1].x) + std::abs(seen[i].y - seen[i - 1].y) +
                  std::abs(seen[i].z - seen[i - 1].z);
    EXPECT_EQ(d, 1) << "step " << i;
  }
  // From (0,0) to (3,2): 3 steps in x and 2 in y, the end cell excluded -> 5 cells visited.
  EXPECT_EQ(seen.size(), 5u);
}

TEST(VoxelRay, StopShortLeavesTheCellsNextToTheEnd) {
  int n = 0;
  traverseRay({0.05f, 0.05f, 0.05f}, {1.05f, 0.05f, 0.05f}, 0.1f, [&](const VoxelKey&) { ++n; },
              0.3f);
  // Cells entered at t = 0, 0.05, 0.15, ..., 0.65 <= 0.7 travel: cells 0..7.
  EXPECT_EQ(n, 8);
}

TEST(OccupancyList, RayLowersCrossedCellsAndRaisesItsEnd) {
  OccupancyUpdate u;
  u.hit = 1.0f;
  u.miss = -0.5f;
  OccupancyList map(0.1f, u);
  map.insertRay({0.05f, 0.05f, 0.05f}, {0.45f, 0.05f, 0.05f});
  EXPECT_EQ(map.size(), 5u);
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(map.logOdds({i, 0, 0}), -0.5f);
  EXPECT_FLOAT_EQ(map.logOdds({4, 0, 0}), 1.0f);
  EXPECT_TRUE(map.occupied({4, 0, 0}));
  EXPECT_FALSE(map.occupied({3, 0, 0}));
  EXPECT_FALSE(map.known({0, 1, 0}));
  EXPECT_EQ(map.occupiedCount(), 1u);
  EXPECT_NEAR(map.probability({4, 0, 0}), 1.0 / (1.0 + std::exp(-1.0)), 1e-6);

  // A second, longer ray through the old end cell carves it: 1.0 - 0.5 = 0.5, still occupied;
  // a third makes it free.
  map.insertRay({0.05f, 0.05f, 0.05f}, {0.85f, 0.05f, 0.05f});
  EXPECT_FLOAT_EQ(map.logOdds({4, 0, 0}), 0.5f);
  map.insertRay({0.05f, 0.05f, 0.05f}, {0.85f, 0.05f, 0.05f});
  EXPECT_FLOAT_EQ(map.logOdds({4, 0, 0}), 0.0f);
  EXPECT_FALSE(map.occupied({4, 0, 0}));
  EXPECT_FLOAT_EQ(map.logOdds({8, 0, 0}), 2.0f);
}

TEST(OccupancyList, ClampsLogOdds) {
  OccupancyUpdate u;
  u.maxLogOdds = 2.0f;
  u.minLogOdds = -1.0f;
  OccupancyList map(0.1f, u);
  const float pts[] = {0.45f, 0.05f, 0.05f};
  for (int i = 0; i < 10; ++i) map.insertScan({0.05f, 0.05f, 0.05f}, pts, 1);
  EXPECT_FLOAT_EQ(map.logOdds({4, 0, 0}), 2.0f);
  EXPECT_FLOAT_EQ(map.logOdds({1, 0, 0}), -1.0f);
}

TEST(OccupancyList, RejectsBadParameters) {
  EXPECT_THROW(OccupancyList(0.0f), std::invalid_argument);
  OccupancyUpdate u;
  u.miss = 0.3f;
  EXPECT_THROW(OccupancyList(0.1f, u), std::invalid_argument);
}
