// Camera projection, screen masks and point-in-polygon with exact counts on hand-built clouds.
#include <gtest/gtest.h>

#include <vector>

#include "core/select/Camera.h"
#include "core/select/PointSet.h"
#include "core/select/ScreenMask.h"
#include "core/select/ScreenSelection.h"

using namespace ghostlab::select;

namespace {

// An orthographic camera looking straight down at the z = 0 plane from z = 10: 100 x 100
// pixels over 10 m x 10 m, so pixel (i, j) has its centre over world
// x = (i + 0.5 - 50) / 10, y = (50 - j - 0.5) / 10.
Camera topDown() {
  return Camera::orthographic({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 5.0f, {100, 100});
}

// One point over the centre of every pixel, at height z.
std::vector<float> pixelGrid(float z = 0) {
  std::vector<float> xyz;
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) {
      xyz.push_back((float(i) + 0.5f - 50.0f) / 10.0f);
      xyz.push_back((50.0f - float(j) - 0.5f) / 10.0f);
      xyz.push_back(z);
    }
  return xyz;
}

PointSet of(const std::vector<float>& xyz) { return PointSet{xyz.data(), xyz.size() / 3, nullptr}; }

}  // namespace

TEST(SelectProjection, OrthographicMapsWorldToPixelCentres) {
  const Camera cam = topDown();
  ScreenPoint s;
  ASSERT_TRUE(cam.project({0.05f, -0.05f, 0.0f}, s));
  EXPECT_NEAR(s.pixel.x(), 50.5f, 1e-4f);
  EXPECT_NEAR(s.pixel.y(), 50.5f, 1e-4f);
  EXPECT_NEAR(s.depth, 10.0f, 1e-5f);
  ASSERT_TRUE(cam.project({-5.0f, 5.0f, 2.0f}, s));  // top-left corner of the view
  EXPECT_NEAR(s.pixel.x(), 0.0f, 1e-4f);
  EXPECT_NEAR(s.pixel.y(), 0.0f, 1e-4f);
  EXPECT_NEAR(s.depth, 8.0f, 1e-5f);
}

TEST(SelectProjection, PerspectiveCentreOffsetAndClipping) {
  // 90 degree vertical field of view, aspect 2: at depth 1 the view spans y in [-1, 1]
  // and x in [-2, 2].
  const Camera cam = Camera::perspective({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 90.0f, {200, 100}, 0.1f, 20.0f);
  ScreenPoint s;
  ASSERT_TRUE(cam.project({0, 0, 0}, s));
  EXPECT_NEAR(s.pixel.x(), 100.0f, 1e-3f);
  EXPECT_NEAR(s.pixel.y(), 50.0f, 1e-3f);
  EXPECT_NEAR(s.depth, 5.0f, 1e-4f);
  ASSERT_TRUE(cam.project({1, 0.5f, 4}, s));  // depth 1: x = 1 is half way right, y = 0.5 a quarter up
  EXPECT_NEAR(s.pixel.x(), 150.0f, 1e-3f);
  EXPECT_NEAR(s.pixel.y(), 25.0f, 1e-3f);
  EXPECT_NEAR(s.depth, 1.0f, 1e-5f);
  EXPECT_FALSE(cam.project({0, 0, 6}, s));     // behind the camera
  EXPECT_FALSE(cam.project({0, 0, 4.95f}, s)); // nearer than the near plane
  EXPECT_FALSE(cam.project({0, 0, -16}, s));   // beyond the far plane
  EXPECT_THROW(Camera(Eigen::Matrix4f::Identity(), Eigen::Matrix4f::Identity(), {0, 10}), std::invalid_argument);
}

TEST(SelectProjection, RectangleSelectsExactlyTheCoveredPixelCentres) {
  const auto xyz = pixelGrid();
  const Camera cam = topDown();
  // Centres 10.5 .. 29.5 across (20 columns) and 20.5 .. 24.5 down (5 rows).
  const ScreenMask rect = ScreenMask::rectangle({30, 25}, {10, 20}, cam.viewport());
  EXPECT_EQ(rect.area(), 100u);
  const Selection sel = selectOnScreen(of(xyz), cam, rect, DepthTest::Through);
  EXPECT_EQ(sel.count(), 100u);
  EXPECT_TRUE(sel.contains(20 * 100 + 10));
  EXPECT_TRUE(sel.contains(24 * 100 + 29));
  EXPECT_FALSE(sel.contains(20 * 100 + 30));
  EXPECT_FALSE(sel.contains(25 * 100 + 10));
  // A rectangle hanging over the view's edge is clipped to the view.
  EXPECT_EQ(selectOnScreen(of(xyz), cam, ScreenMask::rectangle({-50, -50}, {4.9f, 2.6f}, cam.viewport()),
                           DepthTest::Through).count(), 5u * 3u);  // centres 0.5..4.5 across, 0.5..2.5 down
  // Shown mask: hidden points are never selected.
  std::vector<std::uint8_t> shown(xyz.size() / 3, 1);
  shown[20 * 100 + 10] = 0;
  EXPECT_EQ(selectOnScreen(PointSet{xyz.data(), xyz.size() / 3, shown.data()}, cam, rect, DepthTest::Through).count(), 99u);
}

TEST(SelectProjection, LassoLShapeExactCount) {
  const auto xyz = pixelGrid();
  const Camera cam = topDown();
  // Edges on integer pixel lines, so no pixel centre is on an edge:
  // [10,60] x [10,30] (50 x 20) plus [10,30] x [30,60] (20 x 30) = 1600 centres.
  const ScreenPolygon l{{10, 10}, {60, 10}, {60, 30}, {30, 30}, {30, 60}, {10, 60}};
  const ScreenMask mask = ScreenMask::polygon(l, cam.viewport());
  EXPECT_EQ(mask.area(), 1600u);
  EXPECT_EQ(selectOnScreen(of(xyz), cam, mask, DepthTest::Through).count(), 1600u);
  EXPECT_TRUE(polygonContains(l, {20.5f, 50.5f}));
  EXPECT_FALSE(polygonContains(l, {50.5f, 50.5f}));  // the L's missing corner
}

TEST(SelectProjection, RasterisedPolygonAgreesWithExactTestAtEveryPixelCentre) {
  const Viewport vp{100, 100};
  const std::vector<ScreenPolygon> shapes{
      {{3.3f, 7.1f}, {91.7f, 12.9f}, {40.2f, 88.8f}},                              // triangle
      {{10, 10}, {90, 90}, {90, 10}, {10, 90}},                                     // bow tie (even-odd)
      {{-20, 50}, {50, -20}, {120, 50}, {50, 120}},                                 // diamond over the edges
      {{20.5f, 20.5f}, {70.5f, 20.5f}, {70.5f, 60.5f}, {45.5f, 30.5f}, {20.5f, 60.5f}},  // concave, on centres
  };
  for (const auto& poly : shapes) {
    const ScreenMask mask = ScreenMask::polygon(poly, vp);
    std::size_t exact = 0;
    for (int j = 0; j < vp.height; ++j)
      for (int i = 0; i < vp.width; ++i) {
        const bool in = polygonContains(poly, {float(i) + 0.5f, float(j) + 0.5f});
        exact += in;
        ASSERT_EQ(mask.contains(i, j), in) << "pixel " << i << "," << j;
      }
    EXPECT_EQ(mask.area(), exact);
    EXPECT_GT(exact, 0u);
  }
  // Bow tie: two triangles of 40 x 40 pixel centres each side of the crossing.
  EXPECT_EQ(ScreenMask::polygon({{10, 10}, {90, 10}, {10, 90}, {90, 90}}, vp).empty(), false);
  EXPECT_TRUE(ScreenMask::polygon({{1, 1}, {5, 5}}, vp).empty());
}

TEST(SelectProjection, DiscCountsPixelCentresWithinRadius) {
  // Centre on a pixel centre, radius 3: integer offsets with dx^2 + dy^2 <= 9 -> 29.
  const ScreenMask d = ScreenMask::disc({50.5f, 50.5f}, 3.0f, {100, 100});
  EXPECT_EQ(d.area(), 29u);
  const auto xyz = pixelGrid();
  EXPECT_EQ(selectOnScreen(of(xyz), topDown(), d, DepthTest::Through).count(), 29u);
}

TEST(SelectProjection, PerspectiveRectangleThroughTwoPlanes) {
  // Two planes of 11 x 11 points under a perspective camera; a rectangle around the view
  // centre selects the same number of points on each plane only where it spans them.
  std::vector<float> xyz;
  for (float z : {0.0f, -5.0f})
    for (int j = -5; j <= 5; ++j)
      for (int i = -5; i <= 5; ++i) {
        xyz.push_back(float(i) * 0.1f);
        xyz.push_back(float(j) * 0.1f);
        xyz.push_back(z);
      }
  const Camera cam = Camera::perspective({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, 90.0f, {400, 400}, 0.1f, 50.0f);
  // At depth 5 the view spans +-5 m over 400 px: 40 px a metre, 4 px per 0.1 m step.
  // At depth 10 it spans +-10 m: 2 px per step. A box of +-10.5 px round the centre holds
  // x, y in [-0.2625, 0.2625] at depth 5 (5 x 5 points) and [-0.525, 0.525] at depth 10
  // (all 11 x 11).
  const ScreenMask rect = ScreenMask::rectangle({189.5f, 189.5f}, {210.5f, 210.5f}, cam.viewport());
  const Selection sel = selectOnScreen(of(xyz), cam, rect, DepthTest::Through);
  EXPECT_EQ(sel.count(), 25u + 121u);
}

TEST(SelectProjection, DiscAndRectangleAgreeWithExactTestsAtEveryPixelCentre) {
  const Viewport vp{100, 80};
  struct D { float x, y, r; };
  for (const D d : {D{50.5f, 40.5f, 3.0f}, D{17.3f, 62.9f, 11.7f}, D{-4.0f, 10.0f, 20.0f}, D{97.1f, 79.9f, 33.3f},
                    D{40.0f, 40.0f, 0.2f}, D{40.0f, 40.0f, 0.5f}, D{10.0f, 10.0f, 200.0f}}) {
    const ScreenMask m = ScreenMask::disc({d.x, d.y}, d.r, vp);
    std::size_t exact = 0;
    for (int j = 0; j < vp.height; ++j)
      for (int i = 0; i < vp.width; ++i) {
        const float dx = float(i) + 0.5f - d.x, dy = float(j) + 0.5f - d.y;
        const bool in = dx * dx + dy * dy <= d.r * d.r;
        exact += in;
        ASSERT_EQ(m.contains(i, j), in) << "disc " << d.x << "," << d.y << " r " << d.r << " pixel " << i << "," << j;
      }
    EXPECT_EQ(m.area(), exact);
  }
  // Rectangles with corners anywhere, wider than one 64-pixel word included.
  const ScreenMask r = ScreenMask::rectangle({3.7f, 2.2f}, {90.1f, 70.5f}, vp);
  // Centres 4.5 .. 89.5 across (86 columns, two words a row) and 2.5 .. 70.5 down (69 rows;
  // the edge at 70.5 is included).
  EXPECT_EQ(r.area(), 86u * 69u);
  EXPECT_TRUE(r.fillsBox());
  EXPECT_TRUE(r.contains(89, 70));
  EXPECT_FALSE(r.contains(3, 10));
}
