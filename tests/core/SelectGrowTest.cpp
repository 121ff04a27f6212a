// Selection set operations and growth to connected neighbours.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "core/select/NeighbourGrid.h"
#include "core/select/SelectionGrowth.h"

using namespace ghostlab::select;

namespace {
// Points 0..10: a line along x at 0.1 m spacing; points 11..21: a second line 5 m away.
std::vector<float> twoLines() {
  std::vector<float> xyz;
  for (float y : {0.0f, 5.0f})
    for (int i = 0; i <= 10; ++i) {
      xyz.push_back(float(i) * 0.1f);
      xyz.push_back(y);
      xyz.push_back(1.0f);
    }
  return xyz;
}
}  // namespace

TEST(SelectGrow, ModesInvertAndClear) {
  Selection s = Selection::fromIndices(6, {1, 2});
  s.combine(Selection::fromIndices(6, {2, 3}), SelectMode::Add);
  EXPECT_EQ(s.indices(), (std::vector<std::uint32_t>{1, 2, 3}));
  s.combine(Selection::fromIndices(6, {1, 5}), SelectMode::Subtract);
  EXPECT_EQ(s.indices(), (std::vector<std::uint32_t>{2, 3}));
  s.combine(Selection::fromIndices(6, {0}), SelectMode::Replace);
  EXPECT_EQ(s.indices(), (std::vector<std::uint32_t>{0}));
  const std::vector<std::uint8_t> shown{1, 1, 0, 1, 1, 0};
  s.invert(shown.data());
  EXPECT_EQ(s.indices(), (std::vector<std::uint32_t>{1, 3, 4}));
  s.invert();
  EXPECT_EQ(s.indices(), (std::vector<std::uint32_t>{0, 2, 5}));
  s.clear();
  EXPECT_EQ(s.count(), 0u);
  EXPECT_THROW(s.combine(Selection(5), SelectMode::Add), std::invalid_argument);
  EXPECT_THROW(Selection::fromIndices(3, {3}), std::out_of_range);
}

TEST(SelectGrow, NeighbourGridFindsExactlyThePointsWithinRadius) {
  const auto xyz = twoLines();
  const PointSet pts{xyz.data(), 22, nullptr};
  const NeighbourGrid grid(pts, 0.25f);
  std::vector<std::uint32_t> found;
  grid.forEachNeighbour({0.5f, 0.0f, 1.0f}, [&](std::uint32_t j) { found.push_back(j); });
  std::sort(found.begin(), found.end());
  EXPECT_EQ(found, (std::vector<std::uint32_t>{3, 4, 5, 6, 7}));
  EXPECT_THROW(NeighbourGrid(pts, 0.0f), std::invalid_argument);
}

TEST(SelectGrow, GrowsToTheConnectedComponentOnly) {
  const auto xyz = twoLines();
  const PointSet pts{xyz.data(), 22, nullptr};
  Selection s = Selection::fromIndices(22, {0});
  EXPECT_EQ(growSelection(pts, s, 0.15f), 10u);  // the whole first line, not the second
  EXPECT_EQ(s.count(), 11u);
  EXPECT_FALSE(s.contains(11));

  Selection tooSmall = Selection::fromIndices(22, {0});
  EXPECT_EQ(growSelection(pts, tooSmall, 0.05f), 0u);

  Selection rings = Selection::fromIndices(22, {5});
  EXPECT_EQ(growSelection(pts, rings, 0.15f, 2), 4u);  // 3, 4, 6, 7
  EXPECT_EQ(rings.indices(), (std::vector<std::uint32_t>{3, 4, 5, 6, 7}));

  // A hidden point breaks the chain.
  std::vector<std::uint8_t> shown(22, 1);
  shown[5] = 0;
  Selection broken = Selection::fromIndices(22, {0});
  EXPECT_EQ(growSelection(PointSet{xyz.data(), 22, shown.data()}, broken, 0.15f), 4u);
}

TEST(SelectGrow, RingLimitedGrowthMatchesBruteForce) {
  // 1500 seeded random points in a 2 m cube; rings of 0.12 m from two seeds, checked
  // against a brute-force breadth-first search over all pairs.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 2.0f);
  std::vector<float> xyz(3 * 1500);
  for (float& v : xyz) v = u(rng);
  const PointSet pts{xyz.data(), 1500, nullptr};
  const float r = 0.12f;
  for (int steps : {1, 3, 6}) {
    Selection grown = Selection::fromIndices(1500, {10, 700});
    growSelection(pts, grown, r, steps);
    std::vector<std::uint8_t> in(1500, 0);
    in[10] = in[700] = 1;
    std::vector<std::uint32_t> frontier{10, 700};
    for (int s = 0; s < steps; ++s) {
      std::vector<std::uint32_t> next;
      for (std::uint32_t i : frontier)
        for (std::uint32_t j = 0; j < 1500; ++j) {
          const float dx = xyz[3 * j] - xyz[3 * i], dy = xyz[3 * j + 1] - xyz[3 * i + 1], dz = xyz[3 * j + 2] - xyz[3 * i + 2];
          if (!in[j] && dx * dx + dy * dy + dz * dz <= r * r) {
            in[j] = 1;
            next.push_back(j);
          }
        }
      frontier.swap(next);
    }
    EXPECT_EQ(grown, Selection::fromBits(in)) << steps << " rings";
    EXPECT_GT(grown.count(), 2u);
  }
}
