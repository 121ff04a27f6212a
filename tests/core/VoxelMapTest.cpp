// The occupancy list's bricked voxel map against std::map on the same random updates: keys on
// both sides of the origin, clustered as a map's cells are, through several growths.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

#include "core/mapping/VoxelMap.h"

using namespace ghostlab;

namespace {
auto tie(const VoxelKey& k) { return std::tuple(k.x, k.y, k.z); }
}  // namespace

TEST(VoxelMap, MatchesAnOrderedMapThroughGrowth) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coord(-60, 60);
  VoxelMap m;
  std::map<std::tuple<int, int, int>, float> ref;
  for (int i = 0; i < 200000; ++i) {
    const VoxelKey k{coord(rng), coord(rng), coord(rng) / 8};
    const float d = float(i % 7) - 3.0f;
    m[k] += d;
    ref[tie(k)] += d;
  }
  ASSERT_EQ(m.size(), ref.size());
  ASSERT_GT(ref.size(), 20000u);  // hundreds of bricks: the brick table grows several times
  for (const auto& [t, v] : ref) {
    const VoxelKey k{std::get<0>(t), std::get<1>(t), std::get<2>(t)};
    const float* got = m.find(k);
    ASSERT_NE(got, nullptr);
    EXPECT_EQ(*got, v);
  }
  std::size_t seen = 0;
  for (const auto& [k, v] : m) {
    ++seen;
    EXPECT_EQ(ref.at(tie(k)), v);
  }
  EXPECT_EQ(seen, ref.size());
  EXPECT_EQ(m.find(VoxelKey{1000, 0, 0}), nullptr);
  EXPECT_EQ(m.count(VoxelKey{1000, 0, 0}), 0u);
}

TEST(VoxelMap, EmptyAndCleared) {
  VoxelMap m;
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.find(VoxelKey{0, 0, 0}), nullptr);
  EXPECT_EQ(m.begin(), m.end());
  m[VoxelKey{0, 0, 0}] = 1.5f;
  m[VoxelKey{-1, -1, -1}] = -2.0f;
  EXPECT_EQ(m.size(), 2u);
  EXPECT_EQ(*m.find(VoxelKey{-1, -1, -1}), -2.0f);
  m.clear();
  EXPECT_TRUE(m.empty());
  EXPECT_EQ(m.find(VoxelKey{0, 0, 0}), nullptr);
  m[VoxelKey{3, 4, 5}] = 1.0f;  // usable again after clear
  EXPECT_EQ(m.size(), 1u);
}
