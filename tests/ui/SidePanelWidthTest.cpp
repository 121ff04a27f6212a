// The side panels' widths: the layout's rules, the UI state's keys, and dragging a panel's
// inner edge in the real Viewer (one mouse state a frame, as a user's hand gives them).
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <stdexcept>

#include "GuiTestSession.h"
#include "ui/state/AppState.h"
#include "ui/app/Viewer.h"
#include "ui/panels/WindowLayout.h"
#include "ui/render/RenderBackend.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace side_panel_width_test {

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

TEST(SidePanelLayout, TheDefaultsLeaveA1280WindowAsItWas) {
  const WindowLayout l = layoutWindow(PanelsOpen{}, 1280, 800);
  EXPECT_FLOAT_EQ(l.left.w, 270);
  EXPECT_FLOAT_EQ(l.right.w, 330);
  EXPECT_FLOAT_EQ(l.right.x, 950);
  EXPECT_FLOAT_EQ(l.centre.x, 270);
  EXPECT_FLOAT_EQ(l.centre.w, 680);
}

TEST(SidePanelLayout, AskedWidthsAreHonouredWithinTheirLimits) {
  PanelsOpen p;
  p.rightWidth = 700;
  WindowLayout l = layoutWindow(p, 1280, 800);
  EXPECT_FLOAT_EQ(l.right.w, 700);
  EXPECT_FLOAT_EQ(l.right.x, 580);
  EXPECT_FLOAT_EQ(l.centre.w, 1280 - 270 - 700);
  // One side: at most kSideShare of the window.
  p.dataWidth = 160, p.rightWidth = 4000;
  l = layoutWindow(p, 1280, 800);
  EXPECT_FLOAT_EQ(l.right.w, kSideShare * 1280);
  // Never narrower than the minimum.
  p.rightWidth = 10;
  EXPECT_FLOAT_EQ(layoutWindow(p, 1280, 800).right.w, kMinSidePanelWidth);
  // A closed panel gives all its room to the view, whatever width it asked for.
  p.right = false;
  l = layoutWindow(p, 1280, 800);
  EXPECT_FLOAT_EQ(l.right.w, 0);
  EXPECT_FLOAT_EQ(l.centre.w, 1280 - 160);
}

TEST(SidePanelLayout, TwoWidePanelsGiveWayAlikeSoTheViewKeepsItsShare) {
  PanelsOpen p;
  p.dataWidth = 600, p.rightWidth = 600;  // 1200 of 1280: the view would keep 80 px
  const WindowLayout l = layoutWindow(p, 1280, 800);
  EXPECT_FLOAT_EQ(l.left.w + l.right.w, kSidesShare * 1280);
  EXPECT_FLOAT_EQ(l.left.w, l.right.w);
  EXPECT_FLOAT_EQ(l.centre.w, (1 - kSidesShare) * 1280);
  EXPECT_FLOAT_EQ(l.centre.x, l.left.w);
}

TEST(SidePanelState, WidthsRoundTripAndOutOfRangeIsRefusedByName) {
  AppState s;
  s.panels.dataWidth = 300, s.panels.rightWidth = 720;
  const AppState back = appStateFromJson(toJson(s), "state.json");
  EXPECT_FLOAT_EQ(back.panels.dataWidth, 300);
  EXPECT_FLOAT_EQ(back.panels.rightWidth, 720);
  try {
    appStateFromJson(R"({"panels": {"right_width": 20}})", "state.json");
    FAIL() << "a 20 px panel was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("right_width"), std::string::npos) << e.what();
  }
}

ViewerOptions viewerOptions() {
  ViewerOptions o;
  o.loader = [](const std::string&, Progress&) { return guitest::teamSession(); };
  o.synchronousJobs = true;
  o.recentFile = "-";
  return o;
}

constexpr double kDt = 1.0 / 30;

/// The pointer at (x, y), the left button pressed there, moved by dx in `steps` frames and
/// released.
void dragLeftButton(Viewer& v, float x, float y, float dx, int steps) {
  v.frame({InputEvent::move(x, y)}, kDt);
  v.frame({InputEvent::button(input::kLeft, input::kPress)}, kDt);
  for (int i = 1; i <= steps; ++i) v.frame({InputEvent::move(x + dx * float(i) / float(steps), y)}, kDt);
  v.frame({InputEvent::button(input::kLeft, input::kRelease)}, kDt);
  v.frame({}, kDt);
}

TEST(SidePanelEdge, DraggingTheRightPanelsEdgeWidensItAndTheViewGivesTheRoom) {
  auto backend = makeBackend("osmesa", 1280, 800);
  Viewer v(*backend, viewerOptions());
  v.open("team");
  v.frame({}, kDt);
  const Eigen::Matrix4d cameraBefore = v.worldToClip();
  dragLeftButton(v, 950, 300, -250, 5);  // the edge between the view and the right panel
  EXPECT_FLOAT_EQ(v.state().panels.rightWidth, 330 + 250);
  EXPECT_FLOAT_EQ(v.state().panels.dataWidth, kDataPanelWidth);
  const ImGuiWindow* right = ImGui::FindWindowByName("##right");
  ASSERT_NE(right, nullptr);
  EXPECT_FLOAT_EQ(right->Pos.x, 1280 - 580);
  EXPECT_FLOAT_EQ(right->Size.x, 580);
  // The drag resized the panel, it did not orbit the camera (the view's projection follows
  // its new width, so compare the camera's rotation part, which an orbit would change).
  const Eigen::Vector3d upBefore = cameraBefore.row(1).head<3>().normalized();
  const Eigen::Vector3d upAfter = v.worldToClip().row(1).head<3>().normalized();
  EXPECT_TRUE(upAfter.isApprox(upBefore, 1e-9)) << "the camera moved";
  // The Data panel's edge works the same way, to the right.
  dragLeftButton(v, 270, 300, 60, 3);
  EXPECT_FLOAT_EQ(v.state().panels.dataWidth, 330);
}

TEST(SidePanelEdge, ADoubleClickOnTheEdgePutsBackTheDefaultWidth) {
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState s;
  s.panels.rightWidth = 600;
  Viewer v(*backend, viewerOptions(), s);
  v.open("team");
  v.frame({}, kDt);
  const float edge = 1280 - 600;
  v.frame({InputEvent::move(edge, 300)}, kDt);
  for (int i = 0; i < 2; ++i) {
    v.frame({InputEvent::button(input::kLeft, input::kPress)}, kDt);
    v.frame({InputEvent::button(input::kLeft, input::kRelease)}, kDt);
  }
  v.frame({}, kDt);
  EXPECT_FLOAT_EQ(v.state().panels.rightWidth, kRightPanelWidth);
}

TEST(SidePanelEdge, TheToolStripWrapsInsideANarrowView) {
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState s;
  s.panels.rightWidth = 700;  // leaves the view 310 px: the strip's one row would be ~530
  Viewer v(*backend, viewerOptions(), s);
  v.open("team");
  for (int i = 0; i < 3; ++i) v.frame({}, kDt);
  const ImGuiWindow* tools = ImGui::FindWindowByName("##tools");
  ASSERT_NE(tools, nullptr);
  const float viewRight = 1280 - 700;
  EXPECT_LE(tools->Pos.x + tools->Size.x, viewRight);
  EXPECT_GT(tools->Size.y, 80.0f);  // the buttons took more than one row
}

}  // namespace

}  // namespace side_panel_width_test
