// Exhaustive scan alignment on a cross-section grid: a known transform is recovered
// exactly, and the fast search and the parallel distribution agree with the plain loop.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/mapping/CrossSection.h"
#include "core/mapping/FastPoseSearch.h"
#include "core/mapping/PoseSearch.h"

using namespace ghostlab;

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kRes = 0.1;

/// An irregular 8 m x 6 m outline with an alcove and three pillars (global cells).
std::vector<Eigen::Vector2i> roomCells() {
  std::vector<Eigen::Vector2i> c;
  for (int x = 0; x < 80; ++x) { c.emplace_back(x, 0); c.emplace_back(x, 59); }
  for (int y = 0; y < 60; ++y) { c.emplace_back(0, y); if (y < 35) c.emplace_back(79, y); }
  for (int x = 60; x < 80; ++x) c.emplace_back(x, 35);  // alcove
  for (int y = 35; y < 60; ++y) c.emplace_back(60, y);
  for (auto [px, py] : {std::pair{20, 20}, {45, 40}, {30, 10}})
    for (int dx = 0; dx < 3; ++dx)
      for (int dy = 0; dy < 3; ++dy) c.emplace_back(px + dx, py + dy);
  return c;
}

/// Cell centres seen from `pose`, in the pose's frame.
std::vector<Eigen::Vector2d> scanFrom(const std::vector<Eigen::Vector2i>& cells, const Pose2& pose) {
  std::vector<Eigen::Vector2d> out;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  for (const Eigen::Vector2d& w : cellCentres(cells, kRes)) {
    const double dx = w.x() - pose.x, dy = w.y() - pose.y;
    out.emplace_back(c * dx + s * dy, -s * dx + c * dy);
  }
  return out;
}

void expectSameBest(const PoseScore& a, const PoseScore& b) {
  EXPECT_EQ(a.score, b.score);
  EXPECT_EQ(a.k, b.k);
  EXPECT_EQ(a.di, b.di);
  EXPECT_EQ(a.dj, b.dj);
}
}  // namespace

TEST(CrossSection, KeepsOnlyPointsInTheBandAsDistinctCells) {
  // Five points: two share a cell inside the band, one is too low, one too high.
  const std::vector<float> xyz = {0.05f, 0.05f, 3.0f, 0.07f, 0.02f, 2.9f, 0.25f, 0.05f, 3.2f,
                                  0.05f, 0.05f, 2.5f, 0.05f, 0.05f, 3.4f};
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  const auto cells = crossSectionCells(xyz.data(), 5, up, HeightBand{2.8, 3.3}, kRes);
  ASSERT_EQ(cells.size(), 2u);
  EXPECT_EQ(cells[0], Eigen::Vector2i(0, 0));
  EXPECT_EQ(cells[1], Eigen::Vector2i(2, 0));
  // Raising the frame by 0.5 m moves the 2.5 m point into the band, the others out.
  up.translation().z() = 0.5;
  EXPECT_EQ(crossSectionCells(xyz.data(), 5, up, HeightBand{2.8, 3.3}, kRes).size(), 1u);
}

TEST(CrossSection, CoincidentCellsCountsCellsOccupiedInBoth) {
  const auto a = CrossSectionGrid::fromCells({{0, 0}, {1, 0}, {5, 5}, {-3, 2}}, kRes);
  const auto b = CrossSectionGrid::fromCells({{1, 0}, {5, 5}, {7, 7}, {-3, 3}}, kRes);
  EXPECT_EQ(a.occupiedCount(), 4u);
  EXPECT_EQ(a.width(), 9);
  EXPECT_EQ(a.originX(), -3);
  EXPECT_EQ(coincidentCells(a, b), 2u);
  EXPECT_EQ(coincidentCells(b, a), 2u);
  EXPECT_EQ(coincidentCells(a, a), 4u);
}

TEST(PoseSearch, ExhaustiveSearchRecoversAKnownTransformExactly) {
  const auto cells = roomCells();
  const CrossSectionGrid map = CrossSectionGrid::fromCells(cells, kRes);
  // Truth: 4.3 m, 2.7 m, 25 deg. The window starts 0.4 m, -0.3 m and -15 deg off it, with
  // a 5 deg step so that neighbouring headings cannot also place every cell.
  const Pose2 truth{4.3, 2.7, 25 * kDeg};
  const auto scan = scanFrom(cells, truth);
  const SearchWindow w = SearchWindow::around({4.7, 2.4, 10 * kDeg}, 0.8, 40 * kDeg, kRes, 5 * kDeg);
  ASSERT_EQ(w.headingCount, 17);
  const SearchResult r = searchPlain(map, scan, w, true);
  EXPECT_EQ(r.best.score, int(map.occupiedCount()));
  EXPECT_EQ(r.best.k, 8 + 3);
  EXPECT_EQ(r.best.di, -4);
  EXPECT_EQ(r.best.dj, 3);
  EXPECT_NEAR(r.best.pose.x, truth.x, 1e-9);
  EXPECT_NEAR(r.best.pose.y, truth.y, 1e-9);
  EXPECT_NEAR(r.best.pose.theta, truth.theta, 1e-9);
  // The distribution is kept: every pose scored, the surface peaks at the truth.
  EXPECT_EQ(r.volume.size(), std::size_t(17 * 17 * 17));
  EXPECT_EQ(r.surface.size(), std::size_t(17 * 17));
  const std::size_t peak = std::size_t(3 + 8) * 17 + std::size_t(-4 + 8);
  EXPECT_EQ(r.surface[peak], r.best.score);
  EXPECT_EQ(r.surfaceHeading[peak], 11);
  int atPeak = 0;
  for (int s : r.surface) atPeak += s == r.best.score;
  EXPECT_EQ(atPeak, 1);

  // The fast search finds the same pose.
  expectSameBest(searchFast(map, scan, w).best, r.best);
}

TEST(PoseSearch, FastAndParallelSearchesEqualThePlainLoopOnRandomGrids) {
  std::mt19937 rng(20240611);
  for (int trial = 0; trial < 12; ++trial) {
    std::vector<Eigen::Vector2i> mapCells;
    std::bernoulli_distribution occ(trial % 2 ? 0.15 : 0.4);
    for (int y = -5; y < 35; ++y)
      for (int x = 3; x < 43; ++x)
        if (occ(rng)) mapCells.emplace_back(x, y);
    const CrossSectionGrid map = CrossSectionGrid::fromCells(mapCells, kRes);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    std::vector<Eigen::Vector2d> scan(std::size_t(20 + 10 * trial));
    for (auto& p : scan) p = {u(rng), u(rng)};
    const Pose2 centre{2.0 + 0.1 * trial, 1.5, 0.3 * trial};
    const SearchWindow w = SearchWindow::around(centre, 0.1 * (5 + trial), (3 + trial) * kDeg, kRes, kDeg);
    const SearchResult plain = searchPlain(map, scan, w, true);
    const SearchResult dist = searchDistribution(map, scan, w, true);
    const SearchResult fast = searchFast(map, scan, w);
    SCOPED_TRACE(trial);
    expectSameBest(dist.best, plain.best);
    expectSameBest(fast.best, plain.best);
    EXPECT_EQ(dist.volume, plain.volume);
    EXPECT_EQ(dist.surface, plain.surface);
    EXPECT_EQ(dist.surfaceHeading, plain.surfaceHeading);
    EXPECT_EQ(scorePose(map, scan, w, plain.best.k, plain.best.di, plain.best.dj), plain.best.score);
  }
}

TEST(PoseSearch, FullTurnFindsAScanRotatedHalfWayRound) {
  const auto cells = roomCells();
  const CrossSectionGrid map = CrossSectionGrid::fromCells(cells, kRes);
  const Pose2 truth{3.0, 3.0, 180 * kDeg};
  const auto scan = scanFrom(cells, truth);
  const SearchWindow w = SearchWindow::around({3.2, 3.1, 0.0}, 0.5, M_PI, kRes, 2 * kDeg);
  EXPECT_EQ(w.headingCount, 180);
  const SearchResult fast = searchFast(map, scan, w);
  EXPECT_EQ(fast.best.score, int(map.occupiedCount()));
  EXPECT_NEAR(std::abs(fast.best.pose.theta), M_PI, 1e-9);
  EXPECT_NEAR(fast.best.pose.x, 3.0, 1e-9);
  EXPECT_NEAR(fast.best.pose.y, 3.0, 1e-9);
  expectSameBest(fast.best, searchPlain(map, scan, w).best);
}

TEST(PoseSearch, AnEmptyScanScoresZeroAndStaysAtTheCentre) {
  const CrossSectionGrid map = CrossSectionGrid::fromCells(roomCells(), kRes);
  const SearchWindow w = SearchWindow::around({3, 3, 0.2}, 0.3, 2 * kDeg, kRes);
  for (const SearchResult& r : {searchPlain(map, {}, w), searchFast(map, {}, w)}) {
    EXPECT_EQ(r.best.score, 0);
    EXPECT_EQ(r.best.di, 0);
    EXPECT_EQ(r.best.dj, 0);
    EXPECT_EQ(r.best.k, w.centreStep());
  }
}
