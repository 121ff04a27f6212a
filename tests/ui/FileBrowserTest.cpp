// The file browser used from the keyboard as a user does: Ctrl+O, the path typed at once
// (the field has the keyboard, its old text selected), Enter. A session folder opens; a
// plain folder is entered; letters typed there never reach the window's shortcuts.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <filesystem>

#include "../io/TempDir.h"
#include "GuiTestSession.h"
#include "io/SessionSource.h"
#include "io/SessionWriter.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace file_browser_test {

using namespace ghostlab;
using namespace ghostlab::ui;
namespace fs = std::filesystem;

namespace {
constexpr double kDt = 1.0 / 30;

ViewerOptions options() {
  ViewerOptions o;
  o.loader = [](const std::string& source, Progress& p) { return io::loadSession(source, &p); };
  o.synchronousJobs = true;
  o.recentFile = "-";
  return o;
}

void press(Viewer& v, int key, int mods = 0) {
  v.frame({InputEvent::key(key, input::kPress, mods)}, kDt);
  v.frame({InputEvent::key(key, input::kRelease, mods)}, kDt);
}

void type(Viewer& v, const std::string& text) {
  for (char c : text) v.frame({InputEvent::character(unsigned(c))}, kDt);
}

TEST(FileBrowser, CtrlOThenATypedSessionFolderAndEnterOpensIt) {
  test::TempDir d;
  const fs::path folder = d / "run1";
  io::writeSession(io::loadSession("sim:lap-laser:2"), folder);
  auto backend = makeBackend("osmesa", 1280, 800);
  Viewer v(*backend, options());
  v.open("sim:lap-laser:1");
  v.frame({}, kDt);
  const std::string modeBefore = v.state().colourMode;
  press(v, input::letter('o'), input::kCtrl);
  v.frame({}, kDt);
  ASSERT_TRUE(v.state().panels.fileBrowser);
  // The path goes into the field: "c" (next colour mode) and the rest never act as shortcuts.
  type(v, folder.string());
  EXPECT_EQ(v.state().colourMode, modeBefore) << "typed letters reached the shortcuts";
  press(v, input::kEnter);
  v.frame({}, kDt);
  EXPECT_FALSE(v.state().panels.fileBrowser);
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.log().errorCount(), 0u);
  // The folder was opened as a session (not entered): the second seed's team is shown.
  EXPECT_EQ(v.session()->pointCount(), io::loadSession("sim:lap-laser:2").pointCount());
}

TEST(FileBrowser, ATypedPlainFolderIsEnteredAndTheBrowserStaysOpen) {
  test::TempDir d;
  fs::create_directories(d / "clouds");
  auto backend = makeBackend("osmesa", 1280, 800);
  Viewer v(*backend, options());
  v.open("sim:lap-laser:1");
  v.frame({}, kDt);
  const Session* shown = v.session();
  press(v, input::letter('o'), input::kCtrl);
  v.frame({}, kDt);
  type(v, (d / "clouds").string());
  press(v, input::kEnter);
  v.frame({}, kDt);
  EXPECT_TRUE(v.state().panels.fileBrowser);  // still browsing, inside the folder
  EXPECT_EQ(v.session(), shown);
  EXPECT_EQ(v.log().errorCount(), 0u);
}

}  // namespace

}  // namespace file_browser_test
