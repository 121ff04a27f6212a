#include "core/labels/DisputeClusters.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace ghostlab::labels {
namespace {

FusedCloud cloudOf(const std::vector<Eigen::Vector3f>& pts) {
  FusedCloud c;
  for (const auto& p : pts) c.xyz.insert(c.xyz.end(), {p.x(), p.y(), p.z()});
  return c;
}

TEST(DisputeClusters, ConnectedPiecesLargestFirst) {
  // Points 0..7. Disputed: 1 2 3 (a chain 4 cm apart along x), 5 6 (3 cm apart, 1 m away),
  // 7 (alone). 0 and 4 are not disputed (4 would bridge 3 and 5 if it were).
  const FusedCloud cloud = cloudOf({{0, 0, 0},
                                    {1.00f, 0, 0},
                                    {1.04f, 0, 0},
                                    {1.08f, 0, 0},
                                    {1.5f, 0, 0},
                                    {2.0f, 0, 0},
                                    {2.0f, 0.03f, 0},
                                    {3.0f, 3.0f, 1.0f}});
  const std::vector<std::uint32_t> disputed{1, 2, 3, 5, 6, 7};
  const auto cl = clusterDisputes(cloud, disputed, 0.05f);
  ASSERT_EQ(cl.size(), 3u);
  EXPECT_EQ(cl[0].members, (std::vector<std::uint32_t>{0, 1, 2}));  // points 1 2 3
  EXPECT_EQ(cl[1].members, (std::vector<std::uint32_t>{3, 4}));     // points 5 6
  EXPECT_EQ(cl[2].members, (std::vector<std::uint32_t>{5}));        // point 7
  EXPECT_FLOAT_EQ(cl[0].box.min().x(), 1.0f);
  EXPECT_FLOAT_EQ(cl[0].box.max().x(), 1.08f);
  // A radius under the chain's 4 cm steps breaks it into single points.
  EXPECT_EQ(clusterDisputes(cloud, disputed, 0.035f).size(), 5u);
  EXPECT_TRUE(clusterDisputes(cloud, {}, 0.05f).empty());
  EXPECT_THROW(clusterDisputes(cloud, {8}, 0.05f), std::invalid_argument);
  EXPECT_THROW(clusterDisputes(cloud, disputed, 0.0f), std::invalid_argument);
}

// The cell flood against every pair tested: the same pieces on seeded random points (dense
// enough for long chains, sparse enough for many pieces), and a cloud far from the origin.
TEST(DisputeClusters, SameClustersAsTestingEveryPair) {
  for (const float origin : {0.0f, -300.0f}) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.0f, 0.6f);
    std::vector<Eigen::Vector3f> pts;
    for (int i = 0; i < 1500; ++i) pts.emplace_back(origin + u(rng), origin + u(rng), origin + 0.1f * u(rng));
    const FusedCloud cloud = cloudOf(pts);
    std::vector<std::uint32_t> disputed;
    for (std::uint32_t i = 0; i < pts.size(); i += 2) disputed.push_back(i);
    const float radius = 0.03f;
    // Reference: union-find over every pair.
    std::vector<std::size_t> parent(disputed.size());
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    auto find = [&](std::size_t a) {
      while (parent[a] != a) a = parent[a];
      return a;
    };
    for (std::size_t i = 0; i < disputed.size(); ++i)
      for (std::size_t j = i + 1; j < disputed.size(); ++j)
        if ((pts[disputed[i]] - pts[disputed[j]]).squaredNorm() <= radius * radius) parent[std::max(find(i), find(j))] = std::min(find(i), find(j));
    std::vector<std::vector<std::uint32_t>> expected;
    std::vector<std::size_t> pieceOf(disputed.size(), std::size_t(-1));
    for (std::size_t i = 0; i < disputed.size(); ++i) {
      const std::size_t r = find(i);
      if (pieceOf[r] == std::size_t(-1)) pieceOf[r] = expected.size(), expected.emplace_back();
      expected[pieceOf[r]].push_back(std::uint32_t(i));
    }
    std::stable_sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
    const auto got = clusterDisputes(cloud, disputed, radius);
    ASSERT_EQ(got.size(), expected.size());
    ASSERT_GT(expected.size(), 20u);      // many pieces
    ASSERT_GT(expected.front().size(), 20u);  // and long chains
    for (std::size_t c = 0; c < got.size(); ++c) ASSERT_EQ(got[c].members, expected[c]) << "cluster " << c;
  }
}

}  // namespace
}  // namespace ghostlab::labels
