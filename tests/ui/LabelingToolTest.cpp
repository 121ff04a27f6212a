// Hand-labeling end to end through the real Viewer on the offscreen backend, driven by
// scripted input events (the record/replay machinery): pick the lasso with its key, drag a
// lasso over a simulated team, label the selection ghost of robot 0 with Ctrl+1, undo with
// Ctrl+Z, redo with Ctrl+Y; the counts are those core/select computes for that lasso and
// camera. Also the rectangle and box tools, modes, the labeling view and the highlight.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "LabelingTestSupport.h"
#include "core/select/ScreenSelection.h"
#include "ui/render/PngFile.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {
constexpr int kW = 1280, kH = 800;

using labeltest::topDown;

// The 3-D view's region of the window (beside the panels): the selection camera's viewport.
const labeltest::ViewRegion kView = labeltest::viewRegion(kW, kH);

// The same camera as core/select builds it, independently of VTK: the view region's pixels.
select::Camera topDownCamera() {
  return select::Camera::perspective({2.0f, 2.0f, 9.0f}, {2.0f, 2.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, 30.0f, {kView.w, kView.h});
}

// Over the room's right half and its wall, in window pixels; pressed inside the 3-D view
// (x 270..950), it runs on under the right panel, where nothing is drawn or selected.
const select::ScreenPolygon kLasso = {{520, 300}, {1100, 250}, {1150, 650}, {700, 690}, {480, 560}};

select::ScreenPolygon inView(const select::ScreenPolygon& windowPolygon) {
  select::ScreenPolygon out;
  for (const auto& p : windowPolygon) out.push_back(kView.local(p));
  return out;
}

std::size_t countCode(const LabelLayer& l, LabelCode c) { return std::size_t(std::count(l.codes.begin(), l.codes.end(), c)); }

labeltest::Script lassoScript() {
  labeltest::Script s;
  s.key(1, input::letter('l'));                       // the lasso tool
  s.at(3, InputEvent::move(kLasso[0].x(), kLasso[0].y()));
  s.at(4, InputEvent::button(input::kLeft, input::kPress));
  std::uint64_t f = 5;
  for (std::size_t i = 1; i < kLasso.size(); ++i) s.at(f++, InputEvent::move(kLasso[i].x(), kLasso[i].y()));
  s.at(f++, InputEvent::button(input::kLeft, input::kRelease));
  return s;
}
}  // namespace

TEST(LabelingTool, LassoAssignUndoRedoThroughTheViewer) {
  const auto dir = labeltest::freshDir("lasso");
  auto backend = makeBackend("osmesa", kW, kH);
  Viewer v(*backend, labeltest::options(dir), topDown());
  v.open("sim:lap-laser:1");
  ASSERT_NE(v.session(), nullptr);
  const Session& s = *v.session();
  ASSERT_EQ(s.pointCount(), 70590u);

  const auto script = lassoScript().recording();
  labeltest::play(v, script);
  EXPECT_EQ(v.state().tools.tool, "lasso");

  // What core/select gives for this lasso through this camera.
  const select::Camera cam = topDownCamera();
  const select::Selection expected = select::selectOnScreen(select::PointSet::of(s.cloud()), cam,
                                                            select::ScreenMask::polygon(inView(kLasso), cam.viewport()),
                                                            select::DepthTest::Through);
  ASSERT_GT(expected.count(), 1000u);
  ASSERT_LT(expected.count(), s.pointCount());
  LabelingTools& lt = *v.labeling();
  EXPECT_EQ(lt.selection().count(), expected.count());
  EXPECT_TRUE(lt.selection() == expected);
  EXPECT_EQ(v.state().selectedPoints, expected.indices());  // the state carries the selection

  // Ctrl+1: ghost of robot 0.
  labeltest::Script assign;
  assign.key(0, input::k1, input::kCtrl);
  labeltest::play(v, assign.recording());
  ASSERT_TRUE(s.hasHandLabels());
  EXPECT_EQ(countCode(s.handLabels(), label::ghostOf(0)), expected.count());
  for (auto i : expected.indices()) ASSERT_EQ(s.handLabels().codes[i], label::ghostOf(0));
  EXPECT_TRUE(lt.modified());

  // Ctrl+Z undoes it, Ctrl+Y and Ctrl+Shift+Z redo.
  labeltest::Script undo;
  undo.key(0, input::letter('z'), input::kCtrl);
  labeltest::play(v, undo.recording());
  EXPECT_EQ(countCode(s.handLabels(), label::ghostOf(0)), 0u);
  EXPECT_EQ(countCode(s.handLabels(), label::kUnknown), s.pointCount());
  labeltest::Script redo;
  redo.key(0, input::letter('y'), input::kCtrl);
  labeltest::play(v, redo.recording());
  EXPECT_EQ(countCode(s.handLabels(), label::ghostOf(0)), expected.count());
  labeltest::play(v, undo.recording());
  labeltest::Script redo2;
  redo2.key(0, input::letter('z'), input::kCtrl | input::kShift);
  labeltest::play(v, redo2.recording());
  EXPECT_EQ(countCode(s.handLabels(), label::ghostOf(0)), expected.count());
  EXPECT_EQ(lt.labeling().history().undoCount(), 1u);
  EXPECT_EQ(v.log().errorCount(), 0u);

  // The status bar's counts come from the same numbers; the selection is painted white.
  const RgbaImage img = v.capture();
  std::size_t white = 0;
  for (std::size_t i = 0; i + 3 < img.pixels.size(); i += 4)
    white += img.pixels[i] == 255 && img.pixels[i + 1] == 255 && img.pixels[i + 2] == 255;
  EXPECT_GT(white, 200u);
  if (const char* out = std::getenv("GHOSTLAB_TEST_OUTPUT")) writePng(std::filesystem::path(out) / "labeling-lasso.png", img);
}

TEST(LabelingTool, RectangleModesAndVisibleOnly) {
  const auto dir = labeltest::freshDir("rect");
  auto backend = makeBackend("osmesa", kW, kH);
  Viewer v(*backend, labeltest::options(dir), topDown());
  v.open("sim:lap-laser:1");
  const Session& s = *v.session();
  const select::Camera cam = topDownCamera();
  const select::PointSet all = select::PointSet::of(s.cloud());
  auto rect = [&](Eigen::Vector2f a, Eigen::Vector2f b, select::DepthTest d = select::DepthTest::Through) {
    return select::selectOnScreen(all, cam, select::ScreenMask::rectangle(kView.local(a), kView.local(b), cam.viewport()), d);
  };
  auto drag = [&](Eigen::Vector2f a, Eigen::Vector2f b, int mods) {
    labeltest::Script sc;
    sc.at(0, InputEvent::move(a.x(), a.y()));
    sc.at(1, InputEvent::button(input::kLeft, input::kPress, mods));
    sc.at(2, InputEvent::move(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y())));
    sc.at(3, InputEvent::move(b.x(), b.y()));
    sc.at(4, InputEvent::button(input::kLeft, input::kRelease, mods));
    labeltest::play(v, sc.recording());
  };
  labeltest::Script pick;
  pick.key(0, input::letter('s'));
  labeltest::play(v, pick.recording());
  ASSERT_EQ(v.state().tools.tool, "rectangle");
  const Eigen::Vector2f a0(300, 120), b0(900, 400), a1(600, 200), b1(940, 680);  // pressed clear of the tool strip
  drag(a0, b0, 0);
  select::Selection want = rect(a0, b0);
  ASSERT_GT(want.count(), 0u);
  EXPECT_TRUE(v.labeling()->selection() == want);
  drag(a1, b1, input::kShift);  // Shift adds
  want.combine(rect(a1, b1), select::SelectMode::Add);
  EXPECT_TRUE(v.labeling()->selection() == want);
  drag(a1, b1, input::kCtrl);  // Ctrl subtracts
  want.combine(rect(a1, b1), select::SelectMode::Subtract);
  EXPECT_TRUE(v.labeling()->selection() == want);
  EXPECT_EQ(v.state().selectedPoints.size(), want.count());

  // Visible only: points behind nearer ones (in the depth buffer) drop out.
  v.state().tools.visibleOnly = true;
  drag(a0, b0, 0);
  select::VisibilityOptions vis;
  vis.splatPixels = int(v.state().pointSize + 0.5f);
  const select::Selection visible = select::selectOnScreen(all, cam, select::ScreenMask::rectangle(kView.local(a0), kView.local(b0), cam.viewport()),
                                                           select::DepthTest::VisibleOnly, vis);
  EXPECT_TRUE(v.labeling()->selection() == visible);
  EXPECT_LE(visible.count(), rect(a0, b0).count());
}

TEST(LabelingTool, BoxToolSelectsTheDraggedFootprint) {
  const auto dir = labeltest::freshDir("box");
  auto backend = makeBackend("osmesa", kW, kH);
  Viewer v(*backend, labeltest::options(dir), topDown());
  v.open("sim:lap-laser:1");
  const Session& s = *v.session();
  labeltest::Script sc;
  sc.key(0, input::letter('x'));
  // The view's centre is the room centre (2, 2); its height (kView.h px) spans
  // 2 * 9 tan 15 deg metres.
  const Eigen::Vector2f c = kView.centre();
  sc.at(2, InputEvent::move(c.x(), c.y()));
  sc.at(3, InputEvent::button(input::kLeft, input::kPress));
  sc.at(4, InputEvent::move(c.x() + 160, c.y() - 150));
  sc.at(5, InputEvent::button(input::kLeft, input::kRelease));
  labeltest::play(v, sc.recording());
  ASSERT_TRUE(v.labeling()->lastBox());
  const Eigen::AlignedBox3f box = *v.labeling()->lastBox();
  Eigen::AlignedBox3f bounds;
  for (std::size_t i = 0; i < s.pointCount(); ++i) bounds.extend(s.cloud().point(i));
  // The footprint on the floor plane (z = the cloud's lowest point), the box up to its top.
  const float zFloor = bounds.min().z(), metresPerPixel = 2.0f * (9.0f - zFloor) * std::tan(15.0f * float(M_PI) / 180.0f) / float(kView.h);
  EXPECT_NEAR(box.min().x(), 2.0f, 1e-3f);
  EXPECT_NEAR(box.max().x(), 2.0f + 160 * metresPerPixel, 1e-3f);
  EXPECT_NEAR(box.min().y(), 2.0f, 1e-3f);
  EXPECT_NEAR(box.max().y(), 2.0f + 150 * metresPerPixel, 1e-3f);
  EXPECT_FLOAT_EQ(box.min().z(), bounds.min().z());
  EXPECT_FLOAT_EQ(box.max().z(), bounds.max().z());
  std::size_t inside = 0;
  for (std::size_t i = 0; i < s.pointCount(); ++i) inside += box.contains(s.cloud().point(i));
  EXPECT_EQ(v.labeling()->selection().count(), inside);
}

TEST(LabelingTool, HideLabeledAndIsolateARobot) {
  const auto dir = labeltest::freshDir("view");
  auto backend = makeBackend("osmesa", kW, kH);
  Viewer v(*backend, labeltest::options(dir), topDown());
  v.open("sim:lap-laser:1");
  const Session& s = *v.session();
  labeltest::play(v, lassoScript().recording());
  const std::size_t picked = v.labeling()->selection().count();
  labeltest::Script sc;
  sc.key(0, input::k0, input::kCtrl);   // static
  sc.key(2, input::letter('h'));         // hide labeled
  labeltest::play(v, sc.recording());
  EXPECT_TRUE(v.labeling()->viewFilter().hideLabeled);
  EXPECT_EQ(v.stats().drawnPoints, s.pointCount() - picked);
  EXPECT_EQ(v.labeling()->selection().count(), 0u);  // hidden points leave the selection
  // Invert now selects exactly the shown (unlabeled) points.
  labeltest::Script inv;
  inv.key(0, input::letter('i'));
  labeltest::play(v, inv.recording());
  EXPECT_EQ(v.labeling()->selection().count(), s.pointCount() - picked);
  labels::ViewFilter f = v.labeling()->viewFilter();
  f.hideLabeled = false;
  f.robot = 1;
  v.labeling()->setViewFilter(f);
  labeltest::play(v, labeltest::Script().key(0, input::kDelete).recording());
  std::size_t ofRobot1 = 0;
  for (std::size_t i = 0; i < s.pointCount(); ++i) ofRobot1 += s.robotOfPoint(i).id == 1;
  EXPECT_EQ(v.stats().drawnPoints, ofRobot1);
  EXPECT_EQ(v.labeling()->selection().count(), 0u);
}
