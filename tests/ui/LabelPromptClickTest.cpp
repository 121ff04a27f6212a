// The two label prompts (recover the autosave; unsaved labels before quitting) answered the
// way a user answers them: by moving the pointer onto a button of the modal and clicking it,
// through Viewer::frame (ViewerClicks.h: found by ImGui's own hover test along the modal's
// button row).
#include <gtest/gtest.h>

#include <algorithm>

#include "LabelingTestSupport.h"
#include "ViewerClicks.h"
#include "io/LabelAutosave.h"
#include "io/LabelFile.h"
#include "io/SessionWriter.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

using namespace ghostlab;
using namespace ghostlab::ui;
namespace fs = std::filesystem;

namespace {
using clicks::kDt;
const char* const kRecoverTitle = "Recover labels?";
const char* const kUnsavedTitle = "Unsaved labels";

fs::path sessionFolder(const fs::path& dir) {
  const fs::path folder = dir / "team";
  io::writeSession(io::loadSession("sim:lap-laser:1"), folder);
  return folder;
}

// Clicks the button `label` in the bottom row of the modal `title` (where its buttons sit).
// False when the modal is not shown or has no such button.
bool clickModalButton(Viewer& v, const char* title, const char* label) {
  v.frame({}, kDt);  // twice: an auto-sized window takes its size on its second frame
  v.frame({}, kDt);
  const ImGuiWindow* w = clicks::shownWindow(title);
  if (!w) return false;
  const ImGuiStyle& st = ImGui::GetStyle();
  const float y = w->Pos.y + w->Size.y - st.WindowPadding.y - st.FramePadding.y - 0.5f * ImGui::GetFontSize();
  return clicks::clickHovered(v, *w, {clicks::buttonId(*w, label)}, y, {0.0f}, 3.0f);
}

bool modalShown(Viewer& v, const char* title) {
  v.frame({}, kDt);
  return clicks::shownWindow(title) != nullptr;
}

// A recovery file (every point static) newer than the saved labels (none).
LabelLayer writeRecovery(const fs::path& folder) {
  const std::size_t n = io::loadSession(folder.string()).pointCount();
  LabelLayer l{std::vector<LabelCode>(n, label::kUnknown)};
  for (std::size_t i = 0; i < n; i += 3) l.codes[i] = label::kStatic;
  io::writeLabelFile(io::LabelAutosave::recoveryPathFor(folder), l);
  return l;
}

// Labels one point by hand (an unsaved change).
void labelOnePoint(Viewer& v) {
  const Eigen::Vector3f p = v.session()->cloud().point(0);
  v.labeling()->selectInBox(Eigen::AlignedBox3f(p, p), select::SelectMode::Replace, v.state());
  ASSERT_TRUE(v.labeling()->assign(label::ghostOf(1)));
  ASSERT_TRUE(v.labeling()->modified());
}

void pressCtrlQ(Viewer& v) {
  labeltest::play(v, labeltest::Script().key(0, input::letter('q'), input::kCtrl).recording());
}
}  // namespace

TEST(LabelPromptClick, RecoverButtonLoadsTheAutosavedLabels) {
  const fs::path dir = labeltest::freshDir("click-recover");
  const fs::path folder = sessionFolder(dir);
  const LabelLayer autosaved = writeRecovery(folder);
  auto backend = makeBackend("osmesa", 800, 600);
  Viewer v(*backend, labeltest::options(dir));
  v.open(folder.string());
  ASSERT_EQ(v.labeling()->prompt(), LabelPrompt::Recover);
  ASSERT_TRUE(modalShown(v, kRecoverTitle));
  ASSERT_TRUE(clickModalButton(v, kRecoverTitle, "Recover"));
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::None);
  ASSERT_TRUE(v.session()->hasHandLabels());
  EXPECT_EQ(v.session()->handLabels().codes, autosaved.codes);
  EXPECT_TRUE(v.labeling()->modified());  // recovered, not yet saved
  EXPECT_FALSE(modalShown(v, kRecoverTitle));
}

TEST(LabelPromptClick, DiscardButtonDeletesTheRecoveryFileAndKeepsNoLabels) {
  const fs::path dir = labeltest::freshDir("click-discard");
  const fs::path folder = sessionFolder(dir);
  writeRecovery(folder);
  auto backend = makeBackend("osmesa", 800, 600);
  Viewer v(*backend, labeltest::options(dir));
  v.open(folder.string());
  ASSERT_EQ(v.labeling()->prompt(), LabelPrompt::Recover);
  ASSERT_TRUE(clickModalButton(v, kRecoverTitle, "Discard"));
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::None);
  EXPECT_FALSE(fs::exists(io::LabelAutosave::recoveryPathFor(folder)));
  EXPECT_FALSE(v.session()->hasHandLabels());
  EXPECT_FALSE(modalShown(v, kRecoverTitle));
}

TEST(LabelPromptClick, UnsavedPromptCancelStaysThenSaveWritesAndQuits) {
  const fs::path dir = labeltest::freshDir("click-unsaved-save");
  const fs::path folder = sessionFolder(dir);
  auto backend = makeBackend("osmesa", 800, 600);
  Viewer v(*backend, labeltest::options(dir));
  v.open(folder.string());
  labelOnePoint(v);
  const LabelLayer edited = v.session()->handLabels();

  pressCtrlQ(v);
  ASSERT_EQ(v.labeling()->prompt(), LabelPrompt::UnsavedBeforeLeaving);
  ASSERT_TRUE(clickModalButton(v, kUnsavedTitle, "Cancel"));
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::None);
  EXPECT_FALSE(v.quitRequested());
  EXPECT_TRUE(v.labeling()->modified());
  EXPECT_FALSE(fs::exists(folder / "labels/hand.label"));

  pressCtrlQ(v);
  ASSERT_EQ(v.labeling()->prompt(), LabelPrompt::UnsavedBeforeLeaving);
  ASSERT_TRUE(clickModalButton(v, kUnsavedTitle, "Save"));
  EXPECT_TRUE(v.quitRequested());
  EXPECT_FALSE(v.labeling()->modified());
  ASSERT_TRUE(fs::is_regular_file(folder / "labels/hand.label"));
  EXPECT_EQ(io::readLabelFile(folder / "labels/hand.label", v.session()->pointCount()).codes, edited.codes);
}

TEST(LabelPromptClick, UnsavedPromptDiscardQuitsWithoutWriting) {
  const fs::path dir = labeltest::freshDir("click-unsaved-discard");
  const fs::path folder = sessionFolder(dir);
  auto backend = makeBackend("osmesa", 800, 600);
  Viewer v(*backend, labeltest::options(dir));
  v.open(folder.string());
  labelOnePoint(v);
  pressCtrlQ(v);
  ASSERT_EQ(v.labeling()->prompt(), LabelPrompt::UnsavedBeforeLeaving);
  ASSERT_TRUE(clickModalButton(v, kUnsavedTitle, "Discard changes"));
  EXPECT_TRUE(v.quitRequested());
  EXPECT_FALSE(fs::exists(folder / "labels/hand.label"));
}
