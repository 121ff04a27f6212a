// The Data panel's body field of an imported robot, used as a user does: double-click the
// length, select all, type, Enter. The robot's body (and so what the filters take) follows,
// its source reads "edited"; a simulated team's robots (their own bodies) show no field.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include "GuiTestSession.h"
#include "ViewerClicks.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;
using clicks::kDt;

namespace {

void click(Viewer& v) {
  v.frame({InputEvent::button(input::kLeft, input::kPress)}, kDt);
  v.frame({InputEvent::button(input::kLeft, input::kRelease)}, kDt);
}

/// The id of component `k` of robot `robot`'s body field in the Data window.
ImGuiID bodyFieldId(int robot, int k) {
  const ImGuiID window = ImHashStr("Data");
  const ImGuiID row = ImHashData(&robot, sizeof robot, window);
  return ImHashData(&k, sizeof k, ImHashStr("##body", 0, row));
}

/// Moves the pointer down the Data window, over the length field's column (indented 22 px,
/// a third of the row), until ImGui hovers `id`; false if it never does.
bool hover(Viewer& v, ImGuiID id) {
  const ImGuiWindow* w = ImGui::FindWindowByName("Data");
  if (!w) return false;
  for (float y = w->Pos.y + 4; y < w->Pos.y + w->Size.y; y += 4) {
    v.frame({InputEvent::move(w->Pos.x + 50, y)}, kDt);
    if (GImGui->HoveredId == id) return true;
  }
  return false;
}

}  // namespace

TEST(DataPanelBody, AnImportedRobotsBodyIsEditedByTypingItsSize) {
  auto backend = makeBackend("osmesa", 1280, 800);
  ViewerOptions o = guitest::teamViewerOptions();
  o.loader = [](const std::string&, Progress&) {
    Session s = guitest::teamSession();
    for (Robot& r : s.robots) r.bodySource = "default";  // as a log with no body says
    return s;
  };
  o.synchronousJobs = true;
  AppState s;
  Viewer v(*backend, o, s);
  v.open("log");
  v.frame({}, kDt);
  ASSERT_TRUE(hover(v, bodyFieldId(1, 0))) << "no body field for robot 1";
  click(v);
  click(v);  // a double-click: the field takes typed text
  v.frame({InputEvent::key('A', input::kPress, input::kCtrl)}, kDt);
  v.frame({InputEvent::key('A', input::kRelease, input::kCtrl)}, kDt);
  for (char c : std::string("0.8")) v.frame({InputEvent::character(unsigned(c))}, kDt);
  v.frame({InputEvent::key(input::kEnter, input::kPress)}, kDt);
  v.frame({InputEvent::key(input::kEnter, input::kRelease)}, kDt);
  for (int i = 0; i < 3; ++i) v.frame({}, kDt);
  const Robot& r = v.session()->robots[1];
  EXPECT_FLOAT_EQ(r.body.size.x(), 0.8f);
  EXPECT_FLOAT_EQ(r.body.size.y(), RobotBody{}.size.y());
  EXPECT_EQ(r.bodySource, "edited");
  EXPECT_EQ(v.session()->robots[0].bodySource, "default");  // the other robot is left alone
}

TEST(DataPanelBody, ASimulatedTeamsRobotsShowNoBodyField) {
  auto backend = makeBackend("osmesa", 1280, 800);
  ViewerOptions o = guitest::teamViewerOptions();
  o.synchronousJobs = true;
  AppState s;
  Viewer v(*backend, o, s);
  v.open("team");
  v.frame({}, kDt);
  EXPECT_FALSE(hover(v, bodyFieldId(0, 0)));
}
