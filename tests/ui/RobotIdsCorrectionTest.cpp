// Correcting which robot took which scans of a benchmark-layout folder, through the real
// Viewer: the Data panel's "Reassign and save robot_ids.txt" (Viewer::reassignScans) writes
// robot_ids.txt beside pcd/ and reopens the folder with those robots.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "core/analysis/UnnamedLog.h"
#include "core/fusion/ScanTracks.h"
#include "io/KthLayout.h"
#include "io/SessionSource.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;
namespace fs = std::filesystem;

namespace {

struct Folder {
  fs::path path = fs::temp_directory_path() / ("ghostlab-robot-ids-" + std::to_string(::getpid()));
  Folder() { fs::remove_all(path); }
  ~Folder() { fs::remove_all(path); }
};

ViewerOptions loadingOptions() {
  ViewerOptions o;
  o.loader = [](const std::string& src, Progress& p) { return io::loadSession(src, &p); };
  o.recentFile = "-";
  o.synchronousJobs = true;
  return o;
}

std::vector<int> idsInFile(const fs::path& file) {
  std::ifstream in(file);
  std::vector<int> ids;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string stem;
    int id = -1;
    ls >> stem >> id;
    ids.push_back(id);
  }
  return ids;
}

}  // namespace

TEST(RobotIdsCorrection, TheDataPanelsReassignmentIsSavedBesideTheLayoutAndReopened) {
  const Session team = io::loadSession("sim:lap-laser:1");  // two robots, 390 scans
  const std::vector<int> truth = robotOfFrames(team);
  Folder dir;
  io::writeKth(team, dir.path);  // no robot ids: the robots are inferred
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState st;
  Viewer v(*backend, loadingOptions(), st);
  v.open(dir.path.string());
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  const std::size_t scans = v.session()->frames().size();
  ASSERT_EQ(scans, team.frames().size());
  ASSERT_EQ(v.session()->robots.size(), 2u);
  const std::vector<int> inferred = robotOfFrames(*v.session());
  EXPECT_DOUBLE_EQ(trackAgreement(inferred, truth), 1.0);

  // Robot 1's scans in the first half go to a new robot (2): three robots, as saved.
  const std::size_t half = scans / 2;
  v.reassignScans(1, 0, half, 2);
  v.frame({}, 0.1);
  const fs::path file = dir.path / io::kKthRobotIdsFile;
  ASSERT_TRUE(fs::exists(file));
  const std::vector<int> want = reassignScans(inferred, 1, 0, half, 2);
  EXPECT_EQ(idsInFile(file), want);
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.session()->robots.size(), 3u);
  EXPECT_EQ(robotOfFrames(*v.session()), want);
  ASSERT_FALSE(v.session()->importNotes.empty());
  EXPECT_EQ(v.session()->importNotes.back().find("robot_ids.txt") != std::string::npos, true);
  EXPECT_EQ(v.log().errorCount(), 0u);

  // And back: the new robot's scans to robot 1; robot ids stay dense (two robots again).
  v.reassignScans(2, 0, scans - 1, 1);
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.session()->robots.size(), 2u);
  EXPECT_EQ(robotOfFrames(*v.session()), inferred);
  EXPECT_EQ(idsInFile(file), inferred);
}

TEST(RobotIdsCorrection, ClickedInTheDataPanel) {
  const Session team = io::loadSession("sim:lap-laser:1");
  Folder dir;
  io::writeKth(team, dir.path);
  auto backend = makeBackend("osmesa", 1280, 800);
  AppState st;
  Viewer v(*backend, loadingOptions(), st);
  v.open(dir.path.string());
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  ASSERT_EQ(v.session()->robots.size(), 2u);
  auto click = [&v](float x, float y) {
    v.frame({InputEvent::move(x, y)}, 0.1);
    v.frame({}, 0.1);
    v.frame({InputEvent::button(input::kLeft, input::kPress)}, 0.1);
    v.frame({InputEvent::button(input::kLeft, input::kRelease)}, 0.1);
    v.frame({}, 0.1);
  };
  click(100, 366);  // opens "Robots of the scans" (under the two robots)
  // Its defaults: robot0's scans, all of them, go to robot1; the button below them.
  EXPECT_EQ(v.state().robotFix.from, 0);
  EXPECT_EQ(v.state().robotFix.to, 1);
  EXPECT_EQ(v.state().robotFix.last, int(team.frames().size()) - 1);
  click(120, 524);
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.session()->robots.size(), 1u);  // one robot: every scan robot 0, as saved
  EXPECT_EQ(idsInFile(dir.path / io::kKthRobotIdsFile), std::vector<int>(team.frames().size(), 0));
  EXPECT_EQ(v.log().errorCount(), 0u);
}

TEST(RobotIdsCorrection, OnlyABenchmarkLayoutFolderTakesACorrection) {
  auto backend = makeBackend("osmesa", 640, 400);
  AppState st;
  Viewer v(*backend, loadingOptions(), st);
  v.open("sim:lap-laser:1");
  v.frame({}, 0.1);
  ASSERT_NE(v.session(), nullptr);
  v.reassignScans(1, 0, 10, 0);
  v.frame({}, 0.1);
  EXPECT_EQ(v.log().errorCount(), 1u);
  EXPECT_EQ(v.session()->robots.size(), 2u);
}
