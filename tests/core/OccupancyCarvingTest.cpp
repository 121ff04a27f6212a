// The occupancy filter's building blocks (occupied-cell ids, the empty-space distance, the
// jumping ray walk) and its evidence rules (frames not rays, min_frames, the stop-short
// margin grown by pose covariance).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "FilterTestData.h"
#include "core/filters/EmptySpace.h"
#include "core/filters/GridRay.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/OccupiedCells.h"
#include "core/mapping/VoxelRay.h"

using namespace ghostlab;
using Eigen::Vector3f;

namespace {

DenseGrid cube(int cells, float r) {
  return DenseGrid::covering(Eigen::AlignedBox3f(Vector3f::Zero(), Vector3f::Constant(float(cells) * r - 1e-4f)), r, "test");
}

// A wall at x = 3 (21 x 21 points, 2 cm apart) seen from `sensor`.
std::vector<Vector3f> wallAt(float x) {
  std::vector<Vector3f> w;
  for (int j = -10; j <= 10; ++j)
    for (int k = -10; k <= 10; ++k) w.emplace_back(x, 0.02f * float(j) + 0.001f, 1.0f + 0.02f * float(k) + 0.001f);
  return w;
}

}  // namespace

TEST(OccupiedCells, IdsFollowFlatOrder) {
  OccupiedCells occ(200);
  for (std::size_t c : {150u, 3u, 64u, 63u, 199u}) occ.mark(c);
  occ.markAtomic(3);
  occ.finish();
  EXPECT_EQ(occ.count(), 5u);
  EXPECT_EQ(occ.list(), (std::vector<std::uint32_t>{3, 63, 64, 150, 199}));
  EXPECT_EQ(occ.id(3), 0u);
  EXPECT_EQ(occ.id(63), 1u);
  EXPECT_EQ(occ.id(64), 2u);
  EXPECT_EQ(occ.id(199), 4u);
  EXPECT_TRUE(occ.test(150));
  EXPECT_FALSE(occ.test(151));
}

TEST(EmptySpace, ChebyshevDistanceToTheNearestOccupiedCellCapped) {
  const DenseGrid g = cube(20, 0.1f);
  ASSERT_EQ(g.nx, 20);
  OccupiedCells occ(g.cells());
  occ.mark(g.index(5, 5, 5));
  occ.mark(g.index(15, 2, 9));
  occ.finish();
  const EmptySpace e(g, occ);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) {
        const int d1 = std::max({std::abs(x - 5), std::abs(y - 5), std::abs(z - 5)});
        const int d2 = std::max({std::abs(x - 15), std::abs(y - 2), std::abs(z - 9)});
        const int want = std::min({d1, d2, int(EmptySpace::kCap)});
        ASSERT_EQ(int(e.distance[g.index(x, y, z)]), want) << x << " " << y << " " << z;
      }
}

TEST(GridRay, WalksTheSameCellsAsTraverseRay) {
  const DenseGrid g = cube(40, 0.05f);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.001f, 1.99f);
  for (int i = 0; i < 500; ++i) {
    const Vector3f a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    std::vector<std::size_t> ours, ref;
    walkGridRay(g, a, b, 0.0f, [&](std::size_t c) { ours.push_back(c); });
    traverseRay(a, b, g.resolution, [&](const VoxelKey& k) { ref.push_back(g.index(k.x, k.y, k.z)); });
    // Same cells, except where float rounding breaks a tie at a cell corner differently.
    std::set<std::size_t> so(ours.begin(), ours.end()), sr(ref.begin(), ref.end());
    std::size_t common = 0;
    for (std::size_t c : so) common += sr.count(c);
    EXPECT_GE(common + 2, std::max(so.size(), sr.size())) << "ray " << i;
  }
}

TEST(GridRay, JumpingWalkFindsTheOccupiedCellsOfThePlainWalk) {
  const DenseGrid g = cube(64, 0.05f);
  std::mt19937 rng(5);
  OccupiedCells occ(g.cells());
  std::uniform_int_distribution<std::size_t> cell(0, g.cells() - 1);
  for (int i = 0; i < 3000; ++i) occ.mark(cell(rng));
  // A wall of occupied cells, as rooms have.
  for (int y = 0; y < g.ny; ++y)
    for (int z = 0; z < g.nz; ++z) occ.mark(g.index(50, y, z));
  occ.finish();
  const EmptySpace empty(g, occ);
  std::uniform_real_distribution<float> u(0.001f, 3.19f);
  int same = 0, jumpsSaved = 0;
  const int rays = 2000;
  for (int i = 0; i < rays; ++i) {
    const Vector3f a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const float stop = i % 2 ? 0.0f : 0.2f;
    std::vector<std::size_t> plain, jumping;
    const int plainSteps = walkGridRay(g, a, b, stop, [&](std::size_t c) {
      if (occ.test(c)) plain.push_back(c);
    });
    const int steps = walkOccupiedOnRay(g, empty, a, b, stop, [&](std::size_t c) { jumping.push_back(c); });
    for (std::size_t c : jumping) ASSERT_TRUE(occ.test(c));
    same += plain == jumping;
    jumpsSaved += steps < plainSteps;
  }
  EXPECT_GE(same, rays * 995 / 1000);
  EXPECT_GT(jumpsSaved, rays / 2);
}

TEST(OccupancyFilter, CountsFramesNotRays) {
  // A ghost cell hit in frame 0; frame 1 sends many rays through it (a 3 x 3 wall patch
  // behind it): one frame of evidence, 0.85 - 0.4 > 0, so the ghost stays ...
  Session s = test::teamOf(2);
  const Eigen::Vector3d origin(0.0, 0.001, 1.001);
  std::vector<Vector3f> wall = wallAt(3.0f);
  std::vector<Vector3f> first = wall;
  first.emplace_back(1.5f, 0.011f, 1.011f);
  test::addFrame(s, 0, 0.0, Pose2{}, origin, first);
  test::addFrame(s, 0, 1.0, Pose2{}, origin, wall);
  OccupancyFilter f;
  f.params.minFrames = 1;
  Mask m = f.run(s);
  EXPECT_EQ(m[wall.size()], 1);
  // ... and three frames seeing through it remove it (0.85 - 1.2 < 0).
  test::addFrame(s, 0, 2.0, Pose2{}, origin, wall);
  test::addFrame(s, 0, 3.0, Pose2{}, origin, wall);
  m = f.run(s);
  EXPECT_EQ(m[wall.size()], 0);
  EXPECT_EQ(std::count(m.begin(), m.end(), 0), 1);
}

TEST(OccupancyFilter, MinFramesHoldsBackASingleView) {
  Session s = test::teamOf(2);
  const Eigen::Vector3d origin(0.0, 0.001, 1.001);
  std::vector<Vector3f> wall = wallAt(3.0f), first = wall;
  first.emplace_back(1.5f, 0.011f, 1.011f);
  test::addFrame(s, 0, 0.0, Pose2{}, origin, first);
  test::addFrame(s, 0, 1.0, Pose2{}, origin, wall);
  OccupancyFilter f;
  f.params.hit = 0.3f;  // one view through it is enough for the log-odds (0.3 - 0.4 < 0) ...
  f.params.minFrames = 2;
  EXPECT_EQ(f.run(s)[wall.size()], 1);  // ... but not for min_frames
  f.params.minFrames = 1;
  EXPECT_EQ(f.run(s)[wall.size()], 0);
}

TEST(OccupancyFilter, PoseCovarianceKeepsAWallSeenWithRegistrationError) {
  // Frame 0 puts the wall at x = 3.0; three later frames, whose heading is uncertain
  // (sigma 1.5 deg: 8 cm at 3 m), put it 6 cm further and see through frame 0's wall cells.
  Session s = test::teamOf(1);
  const Eigen::Vector3d origin(0.0, 0.001, 1.001);
  test::addFrame(s, 0, 0.0, Pose2{}, origin, wallAt(3.0f));
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  cov(2, 2) = std::pow(1.5 * M_PI / 180.0, 2);
  for (int f = 1; f <= 3; ++f) test::addFrame(s, 0, double(f), Pose2{}, origin, wallAt(3.06f), {}, cov);
  OccupancyFilter filter;
  filter.params.clearance = 0.03f;
  Mask m = filter.run(s);
  EXPECT_EQ(std::count(m.begin(), m.end(), 0), 0);
  filter.params.poseSigmas = 0.0f;  // without the margin, frame 0's wall is carved
  m = filter.run(s);
  EXPECT_GT(std::count(m.begin(), m.begin() + 441, 0), 200);
}

TEST(OccupancyFilter, RejectsBadEvidenceParameters) {
  const Session s = test::cloudOf({{0, 0, 0}});
  OccupancyFilter o;
  o.params.minFrames = 0;
  EXPECT_THROW(o.run(s), std::invalid_argument);
  o = OccupancyFilter();
  o.params.poseSigmas = -1.0f;
  EXPECT_THROW(o.run(s), std::invalid_argument);
  o = OccupancyFilter();
  o.params.maxStop = -0.1f;
  EXPECT_THROW(o.run(s), std::invalid_argument);
}
