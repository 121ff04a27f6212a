// The panel layout the window keeps between runs: the file's round trip, what a missing or
// bad file gives, and the Viewer that reads it when it starts and writes it when it goes.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "../io/TempDir.h"
#include "GuiTestSession.h"
#include "ui/app/PanelLayoutFile.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(PanelLayoutFile, RoundTripsThroughAFolderItMakes) {
  test::TempDir d;
  const std::string file = (d / "config/ghostlab/layout.json").string();
  PanelsOpen p;
  p.data = false, p.logExpanded = true, p.rightWidth = 640;
  EXPECT_EQ(writePanelLayout(file, p), "");
  std::string error;
  const auto back = readPanelLayout(file, error);
  ASSERT_TRUE(back.has_value()) << error;
  EXPECT_EQ(error, "");
  EXPECT_TRUE(*back == p);
  EXPECT_NE(slurp(file).find("\"right_width\": 640"), std::string::npos) << slurp(file);  // readable JSON
}

TEST(PanelLayoutFile, NoFileIsTheDefaultLayoutAndNoError) {
  test::TempDir d;
  std::string error = "stale";
  EXPECT_FALSE(readPanelLayout((d / "layout.json").string(), error).has_value());
  EXPECT_EQ(error, "");
  EXPECT_FALSE(readPanelLayout("", error).has_value());
  EXPECT_EQ(writePanelLayout("", PanelsOpen{}), "");  // nowhere to keep it: nothing to do
}

TEST(PanelLayoutFile, ABadFileIsNamedWithItsKeyAndGivesTheDefaults) {
  test::TempDir d;
  const auto file = d / "layout.json";
  std::ofstream(file) << R"({"data": true, "right_width": "wide"})";
  std::string error;
  EXPECT_FALSE(readPanelLayout(file.string(), error).has_value());
  EXPECT_NE(error.find(file.string()), std::string::npos) << error;
  EXPECT_NE(error.find("right_width"), std::string::npos) << error;
  std::ofstream(file, std::ios::trunc) << "{\"data\": tru";
  EXPECT_FALSE(readPanelLayout(file.string(), error).has_value());
  EXPECT_NE(error.find("not JSON"), std::string::npos) << error;
}

TEST(PanelLayoutFile, AFolderInTheWayIsAnErrorNotACrash) {
  test::TempDir d;
  std::filesystem::create_directories(d / "layout.json");
  EXPECT_NE(writePanelLayout((d / "layout.json").string(), PanelsOpen{}).find("panel layout not saved"), std::string::npos);
}

ViewerOptions options(const std::string& layoutFile) {
  ViewerOptions o;
  o.loader = [](const std::string&, Progress&) { return guitest::teamSession(); };
  o.synchronousJobs = true;
  o.recentFile = "-";
  o.panelLayoutFile = layoutFile;
  return o;
}

TEST(PanelLayoutFile, TheViewerStartsFromTheSavedLayoutAndLeavesItsOwn) {
  test::TempDir d;
  const std::string file = (d / "layout.json").string();
  PanelsOpen saved;
  saved.rightWidth = 600, saved.timeline = false;
  ASSERT_EQ(writePanelLayout(file, saved), "");
  auto backend = makeBackend("osmesa", 1280, 800);
  {
    Viewer v(*backend, options(file));
    EXPECT_FLOAT_EQ(v.state().panels.rightWidth, 600);
    EXPECT_FALSE(v.state().panels.timeline);
    v.open("team");
    v.frame({}, 1.0 / 30);
    v.state().panels.dataWidth = 333;
    v.state().panels.help = true;  // a passing window: not kept
  }
  std::string error;
  const auto left = readPanelLayout(file, error);
  ASSERT_TRUE(left.has_value()) << error;
  EXPECT_FLOAT_EQ(left->dataWidth, 333);
  EXPECT_FLOAT_EQ(left->rightWidth, 600);
  EXPECT_FALSE(left->timeline);
  EXPECT_FALSE(left->help);
}

TEST(PanelLayoutFile, ABadSavedLayoutIsAWarningInTheLogAndTheDefaultsAreUsed) {
  test::TempDir d;
  const auto file = d / "layout.json";
  std::ofstream(file) << R"({"right_width": 5})";
  auto backend = makeBackend("osmesa", 1280, 800);
  Viewer v(*backend, options(file.string()));
  EXPECT_FLOAT_EQ(v.state().panels.rightWidth, kRightPanelWidth);
  bool warned = false;
  for (const LogEntry& e : v.log().entries())
    warned |= e.level == LogLevel::Warning && e.text.find(file.string()) != std::string::npos &&
              e.text.find("right_width") != std::string::npos;
  EXPECT_TRUE(warned);
}

}  // namespace
