// What the labeling shows in the window, checked in pixels and counts: the lasso's outline
// while it is drawn, the brush circle sized by the wheel, proposed labels painted apart from
// confirmed ones, the Metrics tab's hand-vs-truth confusion, and a UI state (tool and
// selection) rendered offscreen as `render --ui` does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>

#include "LabelingTestSupport.h"
#include "core/labels/LabelConfusion.h"
#include "core/labels/LabelProposal.h"
#include "core/select/ScreenSelection.h"
#include "ui/app/WindowLoop.h"
#include "ui/render/PngFile.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace labeling_view_test {

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {
constexpr int kW = 1280, kH = 800;

using labeltest::topDown;

std::size_t pixelsOf(const RgbaImage& img, std::uint8_t r, std::uint8_t g, std::uint8_t b, int x0 = 0, int y0 = 0,
                     int x1 = kW, int y1 = kH) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = 4 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
      n += img.pixels[i] == r && img.pixels[i + 1] == g && img.pixels[i + 2] == b;
    }
  return n;
}

// The tool outline's yellow (255, 230, 60) over the dark view, antialiased: strong red and
// green, little blue (no point colour of these views is like it: greys, robot red and blue).
std::size_t outlinePixels(const RgbaImage& img, int x0, int y0, int x1, int y1) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const std::size_t i = 4 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
      const int r = img.pixels[i], g = img.pixels[i + 1], b = img.pixels[i + 2];
      n += r > 120 && g > 100 && r - b > 70 && g - b > 60;
    }
  return n;
}

void save(const RgbaImage& img, const char* name) {
  if (const char* out = std::getenv("GHOSTLAB_TEST_OUTPUT")) writePng(std::filesystem::path(out) / name, img);
}
}  // namespace

TEST(LabelingView, TheLassoOutlineIsDrawnWhileDragging) {
  const auto dir = labeltest::freshDir("outline");
  auto backend = makeBackend("osmesa", kW, kH);
  AppState st = topDown();
  st.tools.tool = "lasso";
  Viewer v(*backend, labeltest::options(dir), st);
  v.open("sim:lap-laser:1");
  labeltest::Script sc;
  sc.at(0, InputEvent::move(400, 200));
  sc.at(1, InputEvent::button(input::kLeft, input::kPress));
  sc.at(2, InputEvent::move(800, 200));
  sc.at(3, InputEvent::move(800, 600));
  sc.at(4, InputEvent::move(400, 600));
  labeltest::play(v, sc.recording());
  const RgbaImage during = v.capture();
  save(during, "labeling-lasso-drawing.png");
  // The path so far (400,200) -> (800,200) -> (800,600) -> (400,600), closed back to the
  // start: four straight yellow edges of 400 px, 1.5 px wide. Nothing is selected yet.
  const std::size_t top = outlinePixels(during, 420, 195, 780, 206);
  const std::size_t left = outlinePixels(during, 395, 220, 406, 580);
  EXPECT_GE(top, 340u);
  EXPECT_GE(left, 340u);
  EXPECT_EQ(v.labeling()->selection().count(), 0u);
  labeltest::play(v, labeltest::Script().at(0, InputEvent::button(input::kLeft, input::kRelease)).recording());
  EXPECT_GT(v.labeling()->selection().count(), 0u);
  const RgbaImage after = v.capture();
  EXPECT_EQ(outlinePixels(after, 420, 195, 780, 206), 0u);  // the outline is gone
}

TEST(LabelingView, TheWheelSizesTheBrushAndItsCircle) {
  const auto dir = labeltest::freshDir("brush");
  auto backend = makeBackend("osmesa", kW, kH);
  AppState st = topDown();
  st.tools.tool = "brush";
  Viewer v(*backend, labeltest::options(dir), st);
  v.open("sim:lap-laser:1");
  const double zoomBefore = (v.state().camera->position - v.state().camera->focalPoint).norm();
  labeltest::Script sc;
  sc.at(0, InputEvent::move(640, 400));
  sc.at(1, InputEvent::scroll(0, 2));  // two notches up: 20 px * 1.15^2
  labeltest::play(v, sc.recording());
  EXPECT_NEAR(v.state().tools.brushRadius, 20.0f * 1.15f * 1.15f, 1e-3f);
  EXPECT_NEAR(v.labeling()->brushRadius(), 20.0f * 1.15f * 1.15f, 1e-3f);
  ASSERT_TRUE(v.state().camera);  // the wheel did not zoom
  EXPECT_DOUBLE_EQ((v.state().camera->position - v.state().camera->focalPoint).norm(), zoomBefore);
  const RgbaImage img = v.capture();
  save(img, "labeling-brush.png");
  // The circle (radius 26.45 px about (640, 400)) is yellow on its rim, not at its centre.
  EXPECT_GT(outlinePixels(img, 610, 370, 670, 380), 10u);  // crosses y = 373.5
  EXPECT_EQ(outlinePixels(img, 630, 390, 650, 410), 0u);
  // A click paints the disc: the points whose projection falls in it.
  labeltest::Script click;
  click.at(0, InputEvent::button(input::kLeft, input::kPress));
  click.at(1, InputEvent::button(input::kLeft, input::kRelease));
  labeltest::play(v, click.recording());
  // The selection camera is the 3-D view's (beside the panels): its pixels, its aspect.
  const labeltest::ViewRegion view = labeltest::viewRegion(kW, kH);
  const select::Camera cam = select::Camera::perspective({2, 2, 9}, {2, 2, 0}, {0, 1, 0}, 30, {view.w, view.h});
  const select::Selection disc = select::selectOnScreen(
      select::PointSet::of(v.session()->cloud()), cam,
      select::ScreenMask::disc(view.local({640, 400}), v.state().tools.brushRadius, cam.viewport()),
      select::DepthTest::Through);
  EXPECT_EQ(v.labeling()->selection().count(), disc.count());
}

TEST(LabelingView, ProposalsAreShownApartAndConfirmedByHand) {
  const auto dir = labeltest::freshDir("proposals");
  auto backend = makeBackend("osmesa", kW, kH);
  AppState st = topDown();
  st.colourMode = "labels";
  Viewer v(*backend, labeltest::options(dir), st);
  v.open("sim:lap-laser:1");
  const Session& s = *v.session();
  // A keep mask that removes the truth's ghosts: the proposals are ghosts there.
  Mask keep(s.pointCount(), 1);
  for (std::size_t i = 0; i < s.pointCount(); ++i) keep[i] = !label::isGhost(s.truth().codes[i]);
  LabelingTools& lt = *v.labeling();
  lt.propose(keep);
  const LabelLayer proposed = labels::proposeLabels(s, keep);
  EXPECT_EQ(lt.proposedGhosts(), 902u);
  EXPECT_EQ(lt.proposedStatic(), s.pointCount() - 902u);
  v.frame({}, 1.0 / 30);
  // The proposals are painted halfway to white from their class colours; no confirmed
  // label colour (muted static grey) is left in the view.
  const RgbaImage img = v.capture();
  save(img, "labeling-proposals.png");
  EXPECT_GT(pixelsOf(img, 202, 202, 202), 1000u);      // proposed static: (150 + 255) / 2
  EXPECT_EQ(pixelsOf(img, 150, 150, 150, 270, 19, 950, 600), 0u);  // no confirmed static in the view
  ASSERT_TRUE(lt.confirmProposals(false));
  EXPECT_EQ(s.handLabels().codes, proposed.codes);
  EXPECT_EQ(lt.proposedGhosts() + lt.proposedStatic(), 0u);
  v.frame({}, 1.0 / 30);
  EXPECT_GT(pixelsOf(v.capture(), 150, 150, 150, 270, 19, 950, 600), 1000u);  // now confirmed static
  // Hand labels against the truth: every truth ghost labeled a ghost.
  ASSERT_TRUE(lt.confusion());
  const labels::LabelConfusion direct(s.truth(), s.handLabels());
  EXPECT_EQ(lt.confusion()->summary().ghostAsGhost, 902u);
  EXPECT_EQ(lt.confusion()->summary().ghostAsGhost, direct.summary().ghostAsGhost);
  EXPECT_EQ(lt.confusion()->summary().staticAsStatic, s.pointCount() - 902u);
  EXPECT_EQ(lt.confusion()->summary().staticAsGhost, 0u);
  // Undo removes the confirmation in one step, the proposals come back.
  ASSERT_TRUE(lt.undo());
  EXPECT_EQ(lt.proposedGhosts(), 902u);
}

TEST(LabelingView, AUiStateWithAToolAndASelectionRendersOffscreen) {
  const auto dir = labeltest::freshDir("state");
  OffscreenRunOptions run;
  run.source = "sim:lap-laser:1";
  run.state = appStateFromJson(
      R"({"view":"top","colour_mode":"robot","right_tab":"labels",)"
      R"("tools":{"tool":"lasso","mode":"add","visible_only":true,"brush_radius":30,"grow_radius":0.1},)"
      R"("selection":{"box":[0,0,-1,1.5,4.5,3]}})",
      "state.json");
  EXPECT_EQ(run.state.tools.tool, "lasso");
  const std::string json = toJson(run.state);
  const AppState back = appStateFromJson(json, "again");
  EXPECT_EQ(back.tools.mode, "add");
  EXPECT_TRUE(back.tools.visibleOnly);
  EXPECT_FLOAT_EQ(back.tools.brushRadius, 30.0f);
  const RgbaImage img = renderWindowOffscreen(labeltest::options(dir), run);
  save(img, "labeling-state.png");
  // The box's points are selected and painted white (the left wall, x < 1.5 m), and the
  // 3-D box is outlined in cyan.
  EXPECT_GT(pixelsOf(img, 255, 255, 255, 270, 19, 950, 694), 500u);
  std::size_t cyan = 0;  // the box's edges (80, 220, 255), antialiased
  for (int y = 19; y < 694; ++y)
    for (int x = 270; x < 950; ++x) {
      const std::size_t i = 4 * (std::size_t(y) * std::size_t(img.width) + std::size_t(x));
      cyan += img.pixels[i] < 150 && img.pixels[i + 1] > 150 && img.pixels[i + 2] > 190;
    }
  EXPECT_GT(cyan, 400u);
}

TEST(LabelingView, AGrowingCloudKeepsTheToolsWorking) {
  // A live source appends frames to the shown session: the selection, labels and a stale
  // filter mask follow without an exception.
  const auto dir = labeltest::freshDir("growing");
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir), topDown());
  auto session = std::make_shared<Session>(io::loadSession("sim:lap-laser:1"));
  v.show(session, "sim:lap-laser:1");
  LabelingTools& lt = *v.labeling();
  lt.selectInBox(Eigen::AlignedBox3f(Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(1, 1, 3)), select::SelectMode::Replace,
                 v.state());
  ASSERT_TRUE(lt.assign(label::kStatic));
  const std::size_t before = session->pointCount(), staticBefore = v.session()->handLabels().codes.size();
  Mask staleKeep(before, 1);
  FrameData fd;
  fd.meta.robot = 0;
  fd.meta.stamp = session->endTime() + 0.1;
  fd.meta.estimate = Pose2{2.0, 2.0, 0.0};
  fd.meta.sensorPose = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 10; ++i) fd.points.xyz.insert(fd.points.xyz.end(), {0.1f * float(i), 0.2f, 0.3f});
  fd.truth.assign(10, label::kStatic);
  session->append(std::move(fd), PoseSource::AsGiven);
  ASSERT_EQ(session->pointCount(), before + 10);
  EXPECT_EQ(staticBefore, before);
  v.frame({}, 1.0 / 30);
  lt.invertSelection(v.state());
  EXPECT_EQ(lt.selection().size(), before + 10);
  ASSERT_TRUE(lt.assign(label::ghostOf(1)));
  EXPECT_EQ(session->handLabels().size(), before + 10);
  const std::size_t errors = v.log().errorCount();
  lt.propose(staleKeep);  // refused with a message
  EXPECT_EQ(v.log().errorCount(), errors + 1);
  EXPECT_FALSE(lt.labeling().hasProposals());
  ASSERT_TRUE(lt.undo());
  ASSERT_TRUE(lt.undo());
  EXPECT_EQ(std::count(session->handLabels().codes.begin(), session->handLabels().codes.end(), label::kUnknown),
            std::ptrdiff_t(before + 10));
}

}  // namespace labeling_view_test
