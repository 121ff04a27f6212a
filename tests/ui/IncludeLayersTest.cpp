// The folders of ui/ include one way: each may include its own headers and those of the
// folders below it, never those above. From the bottom up:
//   render, colour, timeline, jobs, lod   GL backends, colour modes, the timeline, jobs, LOD
//   scene                                 the VTK scene
//   state                                 the window's plain data: AppState, LogBook,
//                                         InputEvent, Shortcuts, VisiblePoints
//   tools                                 selection and labeling tools
//   panels                                the ImGui panels
//   app                                   the window that drives them all
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <string>

namespace ghostlab::ui {
namespace {

namespace fs = std::filesystem;

TEST(IncludeLayers, EveryIncludeInUiPointsDown) {
  const std::map<std::string, int> rank{{"render", 0}, {"colour", 0}, {"timeline", 0}, {"jobs", 0}, {"lod", 0},
                                        {"scene", 1},  {"state", 2},  {"tools", 3},    {"panels", 4}, {"app", 5}};
  const fs::path ui = fs::path(GHOSTLAB_TEST_DATA).parent_path() / "ui";
  const std::regex include(R"re(^\s*#\s*include\s*"ui/([a-z]+)/)re");
  std::size_t checked = 0;
  for (const auto& e : fs::recursive_directory_iterator(ui)) {
    if (!e.is_regular_file() || (e.path().extension() != ".h" && e.path().extension() != ".cpp")) continue;
    const std::string folder = fs::relative(e.path(), ui).begin()->string();
    ASSERT_TRUE(rank.count(folder)) << "ui/" << folder << " has no layer: add it to this test and its comment";
    std::ifstream in(e.path());
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      ++checked;
      ASSERT_TRUE(rank.count(m[1])) << e.path() << ":" << n << " includes from ui/" << m[1] << ", which has no layer";
      EXPECT_TRUE(m[1] == folder || rank.at(m[1]) < rank.at(folder))
          << e.path() << ":" << n << ": ui/" << folder << " reaches up into ui/" << m[1];
    }
  }
  EXPECT_GT(checked, 100u);  // the scan saw the tree
}

}  // namespace
}  // namespace ghostlab::ui
