// Visible-only (software depth buffer) against through-the-cloud selection.
#include <gtest/gtest.h>

#include <vector>

#include "core/select/BoxSelection.h"
#include "core/select/DepthBuffer.h"
#include "core/select/ScreenSelection.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace select_visibility_test {

using namespace ghostlab::select;

namespace {

Camera topDown() { return Camera::orthographic({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 5.0f, {100, 100}); }

void addPixelPoint(std::vector<float>& xyz, int i, int j, float z) {
  xyz.push_back((float(i) + 0.5f - 50.0f) / 10.0f);
  xyz.push_back((50.0f - float(j) - 0.5f) / 10.0f);
  xyz.push_back(z);
}

// A wall of one point per pixel at z = 0 and a plate over pixels 40..59 x 40..59 at z = 2
// (nearer the camera at z = 10). Wall points come first (indices 0..9999).
std::vector<float> wallAndPlate() {
  std::vector<float> xyz;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) addPixelPoint(xyz, i, j, 0.0f);
  for (int j = 40; j < 60; ++j)
    for (int i = 40; i < 60; ++i) addPixelPoint(xyz, i, j, 2.0f);
  return xyz;
}

}  // namespace

TEST(SelectVisibility, PointBehindAnotherExcludedOnlyWhenVisibleOnly) {
  std::vector<float> xyz;
  addPixelPoint(xyz, 50, 50, 1.0f);   // 0: in front (depth 9)
  addPixelPoint(xyz, 50, 50, 0.0f);   // 1: behind it (depth 10)
  addPixelPoint(xyz, 50, 50, 0.99f);  // 2: 1 cm behind the front one: within tolerance
  addPixelPoint(xyz, 70, 70, 0.0f);   // 3: outside the rectangle
  const PointSet pts{xyz.data(), 4, nullptr};
  const Camera cam = topDown();
  const ScreenMask rect = ScreenMask::rectangle({45, 45}, {55, 55}, cam.viewport());
  const Selection through = selectOnScreen(pts, cam, rect, DepthTest::Through);
  EXPECT_EQ(through.indices(), (std::vector<std::uint32_t>{0, 1, 2}));
  VisibilityOptions opt;
  opt.splatPixels = 1;
  opt.depthTolerance = 0.05f;
  opt.relativeTolerance = 0.0f;
  const Selection visible = selectOnScreen(pts, cam, rect, DepthTest::VisibleOnly, opt);
  EXPECT_EQ(visible.indices(), (std::vector<std::uint32_t>{0, 2}));

  // A hidden point hides nothing: with the front two hidden, the back one is visible.
  const std::vector<std::uint8_t> shown{0, 1, 0, 1};
  const PointSet partly{xyz.data(), 4, shown.data()};
  EXPECT_EQ(selectOnScreen(partly, cam, rect, DepthTest::VisibleOnly, opt).indices(),
            (std::vector<std::uint32_t>{1}));
}

TEST(SelectVisibility, PlateHidesTheWallBehindIt) {
  const auto xyz = wallAndPlate();
  const PointSet pts{xyz.data(), xyz.size() / 3, nullptr};
  const Camera cam = topDown();
  // Pixels 30..69 both ways: 1600 wall points, the plate's 400 in front of 400 of them.
  const ScreenMask rect = ScreenMask::rectangle({30, 30}, {70, 70}, cam.viewport());
  EXPECT_EQ(selectOnScreen(pts, cam, rect, DepthTest::Through).count(), 2000u);

  VisibilityOptions opt;
  opt.splatPixels = 1;
  const Selection v1 = selectOnScreen(pts, cam, rect, DepthTest::VisibleOnly, opt);
  EXPECT_EQ(v1.count(), 1600u);
  for (std::size_t i = 10000; i < 10400; ++i) ASSERT_TRUE(v1.contains(i));  // every plate point
  EXPECT_FALSE(v1.contains(50 * 100 + 50));                                // wall under the plate
  EXPECT_TRUE(v1.contains(35 * 100 + 35));                                 // wall beside it

  // 2 x 2 cells line up with the plate's even edges: the same result.
  opt.splatPixels = 2;
  EXPECT_EQ(selectOnScreen(pts, cam, rect, DepthTest::VisibleOnly, opt).count(), 1600u);
  // 3 x 3 cells: the cells holding column / row 39 also hold plate pixels 40 and 41, so
  // the wall's column 39 and row 39 next to the plate (21 + 21 - 1 = 41 points) hide too.
  opt.splatPixels = 3;
  EXPECT_EQ(selectOnScreen(pts, cam, rect, DepthTest::VisibleOnly, opt).count(), 1600u - 41u);
}

TEST(SelectVisibility, DepthBufferReportsNearestDepth) {
  const auto xyz = wallAndPlate();
  const PointSet pts{xyz.data(), xyz.size() / 3, nullptr};
  VisibilityOptions opt;
  opt.splatPixels = 1;
  const DepthBuffer db(pts, topDown(), PixelRegion::whole({100, 100}), opt);
  EXPECT_NEAR(db.nearest(50.5f, 50.5f), 8.0f, 1e-5f);
  EXPECT_NEAR(db.nearest(10.5f, 10.5f), 10.0f, 1e-5f);
  EXPECT_TRUE(std::isinf(db.nearest(-1.0f, 10.0f)));
  EXPECT_TRUE(db.visible(50.5f, 50.5f, 8.0f));
  EXPECT_FALSE(db.visible(50.5f, 50.5f, 10.0f));
  EXPECT_THROW(DepthBuffer(pts, topDown(), PixelRegion::whole({100, 100}), VisibilityOptions{0, 0.1f, 0.0f}),
               std::invalid_argument);
}

TEST(SelectVisibility, BoxSelectsAlignedAndRotated) {
  // 10 x 10 x 10 points at (i + 0.5) / 10.
  std::vector<float> xyz;
  for (int k = 0; k < 10; ++k)
    for (int j = 0; j < 10; ++j)
      for (int i = 0; i < 10; ++i) {
        xyz.push_back((float(i) + 0.5f) / 10.0f);
        xyz.push_back((float(j) + 0.5f) / 10.0f);
        xyz.push_back((float(k) + 0.5f) / 10.0f);
      }
  const PointSet pts{xyz.data(), 1000, nullptr};
  const auto aligned = SelectionBox::fromAligned(Eigen::AlignedBox3f(Eigen::Vector3f(0.2f, 0.2f, 0.2f),
                                                                     Eigen::Vector3f(0.5f, 0.5f, 0.5f)));
  EXPECT_EQ(selectInBox(pts, aligned).count(), 27u);  // 0.25, 0.35, 0.45 on each axis
  // Half extents (0.2, 0.3, 0.1) turned 90 degrees about z: x in [0.2, 0.8] (6 values),
  // y in [0.3, 0.7] (4), z in [0.4, 0.6] (2).
  SelectionBox turned;
  turned.pose = Eigen::Translation3f(0.5f, 0.5f, 0.5f) * Eigen::AngleAxisf(float(M_PI / 2), Eigen::Vector3f::UnitZ());
  turned.halfSize = {0.2f, 0.3f, 0.1f};
  EXPECT_EQ(selectInBox(pts, turned).count(), 48u);
  EXPECT_TRUE(turned.contains({0.75f, 0.35f, 0.45f}));
  EXPECT_FALSE(turned.contains({0.35f, 0.75f, 0.45f}));
}

}  // namespace select_visibility_test
