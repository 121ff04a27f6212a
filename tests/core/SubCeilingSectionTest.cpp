// The sub-ceiling cross-section of an occupancy list: rays that end in the band raise their
// cells into the section; a later ray through a cell lowers it out again (how the map
// forgets what moved); cells outside the band never enter it.
#include <gtest/gtest.h>

#include "core/mapping/CrossSection.h"
#include "core/mapping/OccupancyList.h"

using namespace ghostlab;

TEST(SubCeilingSection, RaysRaiseTheirEndCellsAndLowerTheCellsTheyCross) {
  OccupancyList list(0.1f);
  const HeightBand band{2.8, 3.3};
  const Eigen::Vector3f origin(0.05f, 0.05f, 3.05f);  // a sensor inside the band
  // A ray along +x ending at x = 1.05: its end cell (10, 0) is raised, the cells it
  // crosses, (0..9, 0), are lowered.
  list.insertRay(origin, {1.05f, 0.05f, 3.05f});
  auto cells = crossSectionCells(list, band);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0], Eigen::Vector2i(10, 0));
  EXPECT_LT(list.logOdds(list.keyOf({0.55f, 0.05f, 3.05f})), 0.0f);
  // Three rays through (10, 0) to x = 2.05 lower it below zero (0.85 - 3 x 0.4) so it
  // leaves the section, and raise (20, 0).
  for (int i = 0; i < 3; ++i) list.insertRay(origin, {2.05f, 0.05f, 3.05f});
  cells = crossSectionCells(list, band);
  ASSERT_EQ(cells.size(), 1u);
  EXPECT_EQ(cells[0], Eigen::Vector2i(20, 0));
  // End cells below the band (a table top at 0.75 m) stay out of the section.
  list.insertRay(origin, {0.05f, 1.05f, 0.75f});
  EXPECT_TRUE(list.occupied(list.keyOf({0.05f, 1.05f, 0.75f})));
  EXPECT_EQ(crossSectionCells(list, band).size(), 1u);
  // A lower band sees it.
  EXPECT_EQ(crossSectionCells(list, HeightBand{0.7, 0.8}).size(), 1u);
}
