// Each offscreen backend makes a context VTK draws into, and reads back what was drawn:
// exact background colour, opaque alpha, top row first, points where the camera puts them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "tests/ui/RenderTestSession.h"
#include "ui/render/RenderBackend.h"
#include "ui/scene/Scene.h"

namespace ghostlab::ui {
namespace {

using testdata::PlacedPoint;
using testdata::placedSession;

class RenderBackendTest : public ::testing::TestWithParam<const char*> {};

/// Pixel (column, row from the top) where the scene's camera projects world point p.
Eigen::Vector2d project(const Scene& scene, int w, int h, const Eigen::Vector3d& p) {
  const Eigen::Vector4d c = scene.worldToClip(w, h) * p.homogeneous();
  const Eigen::Vector2d ndc = c.head<2>() / c.w();
  return {(ndc.x() + 1) * 0.5 * w, (1 - ndc.y()) * 0.5 * h};
}

TEST_P(RenderBackendTest, ClearsToTheBackgroundWithOpaqueAlpha) {
  auto backend = makeBackend(GetParam(), 64, 48);
  EXPECT_STREQ(backend->name(), GetParam());
  EXPECT_EQ(backend->width(), 64);
  EXPECT_EQ(backend->height(), 48);
  EXPECT_FALSE(backend->hasWindow());
  const Session s = placedSession({});
  Scene scene(s);
  scene.showLegend(false);
  scene.setBackground({10, 20, 30});
  scene.render(*backend);
  const RgbaImage img = backend->readPixels();
  ASSERT_EQ(img.width, 64);
  ASSERT_EQ(img.height, 48);
  std::size_t wrong = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const auto* p = img.at(x, y);
      wrong += !(p[0] == 10 && p[1] == 20 && p[2] == 30 && p[3] == 255);
    }
  EXPECT_EQ(wrong, 0u);
}

TEST_P(RenderBackendTest, DrawsAPointInItsColourWhereTheCameraProjectsIt) {
  const int w = 120, h = 90;
  auto backend = makeBackend(GetParam(), w, h);
  // One red-robot point near the room's +y wall (top of a top view), one blue near -y.
  const Session s = placedSession({{{2.0f, 3.5f, 0.5f}, 0}, {{2.0f, 0.5f, 0.5f}, 1}});
  Scene scene(s);
  scene.showLegend(false);
  scene.setBackground({0, 0, 0});
  scene.setPointSize(7);
  scene.setView(parseViewSpec("top"));
  scene.render(*backend);
  const RgbaImage img = backend->readPixels();
  const Eigen::Vector2d red = project(scene, w, h, {2.0, 3.5, 0.5});
  const Eigen::Vector2d blue = project(scene, w, h, {2.0, 0.5, 0.5});
  EXPECT_LT(red.y(), h / 2.0);  // +y is up in the top view: row counted from the top
  EXPECT_GT(blue.y(), h / 2.0);
  const auto* pr = img.at(int(red.x()), int(red.y()));
  const auto* pb = img.at(int(blue.x()), int(blue.y()));
  EXPECT_EQ(int(pr[0]), 220);
  EXPECT_EQ(int(pr[1]), 30);
  EXPECT_EQ(int(pr[2]), 30);
  EXPECT_EQ(int(pb[0]), 30);
  EXPECT_EQ(int(pb[1]), 60);
  EXPECT_EQ(int(pb[2]), 220);
  const auto* corner = img.at(2, 2);
  EXPECT_EQ(int(corner[0]) + corner[1] + corner[2], 0);
  // Drawing only the blue point removes the red one and keeps the blue one.
  scene.setDrawnPoints({1});
  EXPECT_EQ(scene.drawnPointCount(), 1u);
  scene.render(*backend);
  const RgbaImage only = backend->readPixels();
  EXPECT_EQ(int(only.at(int(red.x()), int(red.y()))[0]), 0);
  EXPECT_EQ(int(only.at(int(blue.x()), int(blue.y()))[2]), 220);
}

TEST_P(RenderBackendTest, ResizeChangesTheReadBackSize) {
  auto backend = makeBackend(GetParam(), 32, 32);
  backend->resize(50, 20);
  const Session s = placedSession({});
  Scene scene(s);
  scene.setBackground({1, 2, 3});
  scene.showLegend(false);
  scene.render(*backend);
  const RgbaImage img = backend->readPixels();
  EXPECT_EQ(img.width, 50);
  EXPECT_EQ(img.height, 20);
  EXPECT_EQ(int(img.at(49, 19)[2]), 3);
}

INSTANTIATE_TEST_SUITE_P(Offscreen, RenderBackendTest, ::testing::Values("osmesa", "egl"),
                         [](const auto& info) { return std::string(info.param); });

TEST(RenderBackendNames, UnknownNameAndBadSizeAreRejected) {
  EXPECT_THROW(makeBackend("vulkan", 10, 10), std::invalid_argument);
  EXPECT_THROW(makeBackend("osmesa", 0, 10), std::invalid_argument);
  EXPECT_EQ(backendNames(), (std::vector<std::string>{"osmesa", "egl", "glfw"}));
}

}  // namespace
}  // namespace ghostlab::ui
