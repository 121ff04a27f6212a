#include "core/labels/DisputeClusters.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ghostlab::labels
