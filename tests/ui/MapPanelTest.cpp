// The Map tab: the cross-section it shows is CrossSection's for the band and cell size set
// in the tab (a known session, cells computed by hand), the image drawn lights exactly
// those cells, the depth map keeps each cell's highest point under the band, and the score surface of a
// scan is searchDistribution's (the plain exhaustive loop agrees).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "GuiTestSession.h"
#include "ui/app/MapBinding.h"
#include "ui/app/Viewer.h"
#include "ui/panels/MapPanel.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {
// teamSession's ghost points sit at x = 1 or 3, y = 1 + 0.5 t (t = 0..3), z = 0.1 .. 0.3;
// the floor at z = 0. A band of [0.05, 0.35) at 0.25 m cells holds only the ghosts:
// cells x 4 or 12, y 4, 6, 8, 10.
std::set<std::pair<int, int>> handCells() {
  std::set<std::pair<int, int>> out;
  for (int x : {4, 12})
    for (int y : {4, 6, 8, 10}) out.insert({x, y});
  return out;
}

std::set<std::pair<int, int>> asSet(const std::vector<Eigen::Vector2i>& cells) {
  std::set<std::pair<int, int>> out;
  for (const auto& c : cells) out.insert({c.x(), c.y()});
  return out;
}
}  // namespace

TEST(MapPanel, TheCrossSectionShownIsCrossSectionsForTheTabsBand) {
  auto backend = makeBackend("osmesa", 1280, 800);
  ViewerOptions o = guitest::teamViewerOptions();
  AppState st;
  st.rightTab = RightTab::Map;
  Viewer v(*backend, o, st);
  v.open("team");
  MapTab& tab = v.map().tab;
  tab.zMin = 0.05f;
  tab.zMax = 0.35f;
  tab.resolution = 0.25f;
  v.frame({}, 0.1);
  v.frame({}, 0.1);
  ASSERT_TRUE(tab.layers);  // the tab drew its layers
  const Session& s = *v.session();
  const auto shown = tab.layers->section.occupiedCells();
  EXPECT_EQ(asSet(shown), handCells());
  EXPECT_EQ(shown, crossSectionCells(s.cloud().xyz.data(), s.pointCount(), Eigen::Isometry3d::Identity(),
                                     HeightBand{0.05, 0.35}, 0.25));

  // Moving the band down to the floor shows the floor's cells instead.
  tab.zMin = -0.05f;
  tab.zMax = 0.05f;
  v.frame({}, 0.1);
  const auto floor = asSet(tab.layers->section.occupiedCells());
  EXPECT_EQ(floor, asSet(crossSectionCells(s.cloud().xyz.data(), s.pointCount(), Eigen::Isometry3d::Identity(),
                                           HeightBand{-0.05, 0.05}, 0.25)));
  EXPECT_TRUE(floor.count({0, 0}));  // the floor grid starts at (0, 0)
  EXPECT_NE(floor, handCells());
}

TEST(MapPanel, TheSectionImageLightsExactlyTheOccupiedCells) {
  const Session s = guitest::teamSession();
  const MapLayers L = buildMapLayers(s, HeightBand{0.05, 0.35}, 0.25);
  const auto img = sectionImage(L.section, 0xffffffffu);
  ASSERT_EQ(img.size(), std::size_t(L.section.width() * L.section.height()));
  std::set<std::pair<int, int>> lit;
  for (int y = 0; y < L.section.height(); ++y)
    for (int x = 0; x < L.section.width(); ++x)
      if (img[std::size_t(y * L.section.width() + x)]) lit.insert({L.section.originX() + x, L.section.originY() + y});
  EXPECT_EQ(lit, handCells());
}

TEST(MapPanel, TheDepthMapKeepsEachCellsHighestPointAndPosesFollowTheFrames) {
  const Session s = guitest::teamSession();
  // Cell (4, 4) holds the floor (z 0) and robot 0's ghosts at z 0.1 .. 0.3: under a band
  // from 0.35 its top is 0.3; under a band from 0.22 it is 0.2 (points in or above the
  // band are not the depth map's).
  const MapLayers L = buildMapLayers(s, HeightBand{0.35, 0.5}, 0.25);
  const int ix = 4 - L.depthOriginX, iy = 4 - L.depthOriginY;
  EXPECT_NEAR(L.depthTop[std::size_t(iy * L.depthWidth + ix)], 0.3f, 1e-6f);
  const MapLayers low = buildMapLayers(s, HeightBand{0.22, 0.5}, 0.25);
  EXPECT_NEAR(low.depthTop[std::size_t(iy * low.depthWidth + ix)], 0.2f, 1e-6f);
  ASSERT_EQ(L.poses.size(), 2u);
  ASSERT_EQ(L.poses[1].size(), 4u);
  EXPECT_DOUBLE_EQ(L.poses[1][3].x, 3.0);
  EXPECT_DOUBLE_EQ(L.poses[1][3].y, 2.5);
}

TEST(MapPanel, TheScoreSurfaceIsTheExhaustiveSearchsDistribution) {
  const Session s = guitest::teamSession();
  const HeightBand floorBand{-0.05, 0.05};
  const ScoreSurface sf = scoreSurfaceOf(s, 2, floorBand, 0.1, 0.3, 2.0 * M_PI / 180.0);
  ASSERT_EQ(sf.result.surface.size(), std::size_t(sf.result.nx * sf.result.ny));
  EXPECT_EQ(sf.result.nx, 7);
  EXPECT_EQ(sf.maxScore, sf.result.best.score);
  EXPECT_GT(sf.maxScore, 0);
  // Same map and scan through the plain loop.
  std::vector<float> others;
  const Frame& f = s.frames()[2];
  for (std::size_t i = 0; i < s.pointCount(); ++i)
    if (i < f.offset || i >= f.offset + f.count)
      others.insert(others.end(), s.cloud().xyz.begin() + std::ptrdiff_t(3 * i), s.cloud().xyz.begin() + std::ptrdiff_t(3 * i + 3));
  const auto map = CrossSectionGrid::fromCells(
      crossSectionCells(others.data(), others.size() / 3, Eigen::Isometry3d::Identity(), floorBand, 0.1), 0.1);
  std::vector<Eigen::Vector2d> scan;
  for (std::size_t i = 0; i < f.count; ++i)
    if (floorBand.contains(f.localXyz[3 * i + 2])) scan.emplace_back(f.localXyz[3 * i], f.localXyz[3 * i + 1]);
  const SearchResult plain = searchPlain(map, scan, sf.window);
  EXPECT_EQ(plain.surface, sf.result.surface);
  EXPECT_EQ(plain.best.score, sf.result.best.score);
}
