// End to end at the tool layer: scripted pointer events -> selection -> assign -> undo.
#include <gtest/gtest.h>

#include <vector>

#include "core/labels/EditHistory.h"
#include "core/labels/LabelAssignment.h"
#include "core/select/ScreenIndex.h"
#include "core/select/SelectionTool.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace select_tool_test {

using namespace ghostlab;
using namespace ghostlab::select;

namespace {

Camera topDown() { return Camera::orthographic({0, 0, 10}, {0, 0, 0}, {0, 1, 0}, 5.0f, {100, 100}); }

// One point over each pixel centre at z = 0, then a second layer at z = 1 over pixels
// 40..59 x 40..59 (indices 10000..10399).
std::vector<float> cloud() {
  std::vector<float> xyz;
  auto add = [&](int i, int j, float z) {
    xyz.insert(xyz.end(), {(float(i) + 0.5f - 50.0f) / 10.0f, (50.0f - float(j) - 0.5f) / 10.0f, z});
  };
  for (int j = 0; j < 100; ++j)
    for (int i = 0; i < 100; ++i) add(i, j, 0.0f);
  for (int j = 40; j < 60; ++j)
    for (int i = 40; i < 60; ++i) add(i, j, 1.0f);
  return xyz;
}

}  // namespace

TEST(SelectTool, RectangleDragAssignUndo) {
  const auto xyz = cloud();
  const PointSet pts{xyz.data(), xyz.size() / 3, nullptr};
  const Camera cam = topDown();
  Selection sel(pts.count);
  SelectionTool rect(ToolKind::Rectangle);

  EXPECT_FALSE(rect.handle(PointerEvent::press(10, 20), pts, cam, sel));
  EXPECT_TRUE(rect.active());
  EXPECT_FALSE(rect.handle(PointerEvent::move(20, 22), pts, cam, sel));
  EXPECT_FALSE(rect.handle(PointerEvent::move(30, 25), pts, cam, sel));
  ASSERT_EQ(rect.outline().size(), 4u);
  EXPECT_EQ(rect.outline()[2], Eigen::Vector2f(30, 25));
  EXPECT_TRUE(rect.handle(PointerEvent::release(30, 25), pts, cam, sel));
  EXPECT_FALSE(rect.active());
  EXPECT_EQ(sel.count(), 100u);  // 20 columns x 5 rows

  LabelLayer labels{std::vector<LabelCode>(pts.count, label::kUnknown)};
  labels::EditHistory history;
  ASSERT_TRUE(history.apply(labels, labels::assignLabel(labels, sel, label::ghostOf(1))));
  EXPECT_EQ(labels.countGhosts(), 100u);
  EXPECT_EQ(labels.codes[20 * 100 + 10], label::ghostOf(1));

  // Shift-drag a second rectangle adds; Ctrl-drag subtracts.
  rect.handle(PointerEvent::press(10, 30, {true, false}), pts, cam, sel);
  rect.handle(PointerEvent::release(20, 32, {true, false}), pts, cam, sel);
  EXPECT_EQ(sel.count(), 100u + 20u);
  rect.handle(PointerEvent::press(10, 20, {false, true}), pts, cam, sel);
  rect.handle(PointerEvent::release(20, 25, {false, true}), pts, cam, sel);
  EXPECT_EQ(sel.count(), 120u - 50u);
  ASSERT_TRUE(history.apply(labels, labels::assignLabel(labels, sel, label::kStatic)));
  EXPECT_EQ(labels.countGhosts(), 50u);
  EXPECT_EQ(labels.countStatic(), 70u);

  ASSERT_TRUE(history.undo(labels));
  EXPECT_EQ(labels.countGhosts(), 100u);
  EXPECT_EQ(labels.countStatic(), 0u);
  ASSERT_TRUE(history.undo(labels));
  EXPECT_EQ(labels.countUnknown(), pts.count);

  // A cancelled drag changes nothing.
  const Selection before = sel;
  rect.handle(PointerEvent::press(0, 0), pts, cam, sel);
  rect.handle(PointerEvent::cancel(), pts, cam, sel);
  EXPECT_FALSE(rect.handle(PointerEvent::release(99, 99), pts, cam, sel));
  EXPECT_EQ(sel, before);
}

TEST(SelectTool, LassoVisibleOnlySkipsTheOccludedLayer) {
  const auto xyz = cloud();
  const PointSet pts{xyz.data(), xyz.size() / 3, nullptr};
  const Camera cam = topDown();
  SelectionTool lasso(ToolKind::Lasso);
  lasso.settings().depth = DepthTest::VisibleOnly;
  lasso.settings().visibility.splatPixels = 1;
  // A square drawn as a lasso from (30,30) clockwise, with intermediate moves.
  Selection sel(pts.count);
  lasso.handle(PointerEvent::press(30, 30), pts, cam, sel);
  for (float x = 31; x <= 70; x += 1) lasso.handle(PointerEvent::move(x, 30), pts, cam, sel);
  for (float y = 31; y <= 70; y += 1) lasso.handle(PointerEvent::move(70, y), pts, cam, sel);
  for (float x = 69; x >= 30; x -= 1) lasso.handle(PointerEvent::move(x, 70), pts, cam, sel);
  // Moves one pixel apart are recorded every lassoSpacing = 2 px: 1 + 3 x 20 vertices.
  EXPECT_EQ(lasso.outline().size(), 61u);
  EXPECT_TRUE(lasso.handle(PointerEvent::release(30, 31), pts, cam, sel));
  // 40 x 40 pixel centres; under the upper layer's 400 only the upper points are visible.
  EXPECT_EQ(sel.count(), 1600u);
  EXPECT_TRUE(sel.contains(10000));
  EXPECT_FALSE(sel.contains(40 * 100 + 40));

  lasso.settings().depth = DepthTest::Through;
  lasso.handle(PointerEvent::press(30, 30), pts, cam, sel);
  lasso.handle(PointerEvent::move(70, 30), pts, cam, sel);
  lasso.handle(PointerEvent::move(70, 70), pts, cam, sel);
  lasso.handle(PointerEvent::release(30, 70), pts, cam, sel);
  EXPECT_EQ(sel.count(), 2000u);
}

TEST(SelectTool, BrushStrokeAndWheel) {
  const auto xyz = cloud();
  const PointSet pts{xyz.data(), xyz.size() / 3, nullptr};
  const Camera cam = topDown();
  SelectionTool brush(ToolKind::Brush);
  brush.settings().brushRadius = 3.0f;
  Selection sel(pts.count);
  EXPECT_TRUE(brush.handle(PointerEvent::press(10.5f, 10.5f), pts, cam, sel));
  EXPECT_EQ(sel.count(), 29u);  // pixel centres within 3 px
  brush.handle(PointerEvent::release(10.5f, 10.5f), pts, cam, sel);

  // Wheel: one notch up grows by the factor, clamped at the limits.
  brush.handle(PointerEvent::scroll(1), pts, cam, sel);
  EXPECT_FLOAT_EQ(brush.settings().brushRadius, 3.0f * 1.15f);
  brush.handle(PointerEvent::scroll(-100), pts, cam, sel);
  EXPECT_FLOAT_EQ(brush.settings().brushRadius, brush.settings().minBrushRadius);
  brush.settings().brushRadius = 2.0f;

  // A replacing stroke from (20.5, 80.5) to (40.5, 80.5), radius 2: dabs one pixel apart
  // paint a stadium: rows dy = 0 (25), +-1 (23 each), +-2 (21 each) = 113 pixel centres.
  brush.handle(PointerEvent::press(20.5f, 80.5f), pts, cam, sel);
  brush.handle(PointerEvent::move(40.5f, 80.5f), pts, cam, sel);
  brush.handle(PointerEvent::release(40.5f, 80.5f), pts, cam, sel);
  EXPECT_EQ(sel.count(), 113u);
  // Ctrl-brush over the middle subtracts a disc of radius 2 (13 centres).
  brush.handle(PointerEvent::press(30.5f, 80.5f, {false, true}), pts, cam, sel);
  brush.handle(PointerEvent::release(30.5f, 80.5f, {false, true}), pts, cam, sel);
  EXPECT_EQ(sel.count(), 100u);

  // Visible-only brush over the upper layer takes only its points.
  brush.settings().depth = DepthTest::VisibleOnly;
  brush.settings().visibility.splatPixels = 1;
  brush.handle(PointerEvent::press(50.5f, 50.5f), pts, cam, sel);
  brush.handle(PointerEvent::release(50.5f, 50.5f), pts, cam, sel);
  EXPECT_EQ(sel.count(), 13u);
  for (auto i : sel.indices()) EXPECT_GE(i, 10000u);
}

TEST(SelectTool, ScreenIndexMarksWhatTheFullProjectionSelects) {
  const auto xyz = cloud();
  const PointSet pts{xyz.data(), xyz.size() / 3, nullptr};
  const Camera cam = topDown();
  VisibilityOptions opt;
  opt.splatPixels = 1;
  const DepthBuffer depth(pts, cam, PixelRegion::whole(cam.viewport()), opt);
  for (const DepthBuffer* d : {static_cast<const DepthBuffer*>(nullptr), &depth}) {
    const ScreenIndex index(pts, cam, d, 7);  // tiles that do not divide the view
    EXPECT_EQ(index.indexedPoints(), d ? 10000u : 10400u);
    for (const ScreenMask& m : {ScreenMask::disc({45.2f, 52.7f}, 9.5f, cam.viewport()),
                                ScreenMask::rectangle({0, 0}, {100, 100}, cam.viewport()),
                                ScreenMask::polygon({{3, 90}, {97, 80}, {50, 5}}, cam.viewport())}) {
      Selection viaIndex(pts.count);
      const std::size_t changed = index.mark(m, viaIndex, true);
      const Selection direct = selectOnScreen(pts, cam, m, d);
      EXPECT_EQ(changed, direct.count());
      EXPECT_EQ(viaIndex, direct);
      EXPECT_EQ(index.mark(m, viaIndex, false), direct.count());
      EXPECT_TRUE(viaIndex.empty());
    }
  }
}

}  // namespace select_tool_test
