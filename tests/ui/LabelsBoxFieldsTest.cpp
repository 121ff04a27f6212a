// The Labels tab's "3-D box" fields, used as a user does: the tree opened with a click, a
// field typed into (double-click, Ctrl+A, the digits, Enter), "Select in box" clicked. The
// widgets are found by their ImGui ids and ImGui's own hover test, not by pixel positions.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>

#include "GuiTestSession.h"
#include "ViewerClicks.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace labels_box_fields_test {

using namespace ghostlab;
using namespace ghostlab::ui;
using clicks::kDt;

namespace {

/// Moves the pointer down the column x of the right panel from row `from` until ImGui
/// hovers one of `ids`; returns the row, or -1.
float rowHovering(Viewer& v, float x, float from, const std::vector<ImGuiID>& ids) {
  const ImGuiWindow* right = ImGui::FindWindowByName("##right");
  if (!right) return -1;
  for (float y = std::max(from, right->Pos.y + 4); y < right->Pos.y + right->Size.y; y += 4) {
    v.frame({InputEvent::move(x, y)}, kDt);
    if (std::find(ids.begin(), ids.end(), GImGui->HoveredId) != ids.end()) return y;
  }
  return -1;
}

void click(Viewer& v) {
  v.frame({InputEvent::button(input::kLeft, input::kPress)}, kDt);
  v.frame({InputEvent::button(input::kLeft, input::kRelease)}, kDt);
}

TEST(LabelsBoxFields, AnEditedFieldStaysAndSelectsWhatItSays) {
  auto backend = makeBackend("osmesa", 1280, 800);
  ViewerOptions o;
  o.loader = [](const std::string&, Progress&) { return guitest::teamSession(); };
  o.synchronousJobs = true;
  o.recentFile = "-";
  AppState s;
  s.rightTab = RightTab::Labels;
  s.selectedBox = Eigen::AlignedBox3f(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 2));  // the last box
  Viewer v(*backend, o, s);
  v.open("team");
  v.frame({}, kDt);
  ASSERT_NE(v.labeling(), nullptr);
  ASSERT_TRUE(v.labeling()->lastBox());
  const ImGuiWindow* right = ImGui::FindWindowByName("##right");
  ASSERT_NE(right, nullptr);

  // The tree node "3-D box" and, once open, its widgets, under each tab's id.
  std::vector<ImGuiID> tree, minX, select;
  for (ImGuiID tab : clicks::buttonIdsInTabs("")) {  // (ImHashStr of "" is the seed: the tab's own id)
    const ImGuiID node = ImHashStr("3-D box", 0, tab);
    tree.push_back(node);
    const int first = 0;  // DragFloat3 pushes "min", then each component's index
    minX.push_back(ImHashData(&first, sizeof first, ImHashStr("min", 0, node)));
    select.push_back(ImHashStr("Select in box", 0, node));
  }
  const float x = right->Pos.x + 40;
  const float treeRow = rowHovering(v, x, 0, tree);
  ASSERT_GT(treeRow, 0) << "no '3-D box' tree node in the Labels tab";
  click(v);
  v.frame({}, kDt);
  const float minRow = rowHovering(v, x, treeRow, minX);
  ASSERT_GT(minRow, 0) << "no min x field";
  click(v);
  click(v);  // a double-click: the field takes typed text
  v.frame({InputEvent::key('A', input::kPress, input::kCtrl)}, kDt);
  v.frame({InputEvent::key('A', input::kRelease, input::kCtrl)}, kDt);
  for (char c : std::string("0.5")) v.frame({InputEvent::character(unsigned(c))}, kDt);
  v.frame({InputEvent::key(input::kEnter, input::kPress)}, kDt);
  v.frame({InputEvent::key(input::kEnter, input::kRelease)}, kDt);
  for (int i = 0; i < 5; ++i) v.frame({}, kDt);  // (the last box, copied every frame, undid the edit here)
  ASSERT_GT(rowHovering(v, x, minRow, select), 0) << "no 'Select in box' button";
  click(v);
  v.frame({}, kDt);
  ASSERT_TRUE(v.labeling()->lastBox());
  EXPECT_FLOAT_EQ(v.labeling()->lastBox()->min().x(), 0.5f);
  EXPECT_FLOAT_EQ(v.labeling()->lastBox()->max().z(), 2.0f);
  std::size_t inside = 0;
  const Eigen::AlignedBox3f box(Eigen::Vector3f(0.5f, 0, 0), Eigen::Vector3f(1, 1, 2));
  for (std::size_t i = 0; i < v.session()->pointCount(); ++i) inside += box.contains(v.session()->cloud().point(i));
  EXPECT_EQ(v.labeling()->selection().count(), inside);
}

}  // namespace

}  // namespace labels_box_fields_test
