// Hand labels and files through the Viewer: saved labels survive reopening (a session
// folder, a simulated team), the autosave's recovery file is offered when it is newer than
// the saved labels (accept, decline), unsaved labels stop a quit until answered, and
// imports of another point count are refused with a message.
#include <gtest/gtest.h>

#include <fstream>

#include "LabelingTestSupport.h"
#include "core/select/BoxSelection.h"
#include "io/LabelAutosave.h"
#include "io/LabelFile.h"
#include "io/SessionManifest.h"
#include "io/SessionWriter.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace labeling_files_test {

using namespace ghostlab;
using namespace ghostlab::ui;
namespace fs = std::filesystem;

namespace {
const Eigen::AlignedBox3f kCorner(Eigen::Vector3f(-1, -1, -1), Eigen::Vector3f(1.5f, 1.5f, 3));

// A session folder written from the simulated team.
fs::path sessionFolder(const fs::path& dir) {
  const fs::path folder = dir / "team";
  io::writeSession(io::loadSession("sim:lap-laser:1"), folder);
  return folder;
}

// Selects the points in kCorner and labels them `code` with the keyboard.
void labelCorner(Viewer& v, LabelCode code, int key) {
  v.labeling()->selectInBox(kCorner, select::SelectMode::Replace, v.state());
  labeltest::play(v, labeltest::Script().key(0, key, input::kCtrl).recording());
  ASSERT_GT(std::count(v.session()->handLabels().codes.begin(), v.session()->handLabels().codes.end(), code), 0);
}

std::size_t inCorner(const Session& s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.pointCount(); ++i) n += kCorner.contains(s.cloud().point(i));
  return n;
}
}  // namespace

TEST(LabelingFiles, SaveThenReopenASessionFolderKeepsTheLabels) {
  const fs::path dir = labeltest::freshDir("save-folder");
  const fs::path folder = sessionFolder(dir);
  LabelLayer saved;
  {
    auto backend = makeBackend("osmesa", 640, 480);
    Viewer v(*backend, labeltest::options(dir));
    v.open(folder.string());
    ASSERT_NE(v.session(), nullptr);
    EXPECT_FALSE(v.session()->hasHandLabels());
    labelCorner(v, label::ghostOf(1), input::k2);
    EXPECT_TRUE(v.labeling()->modified());
    labeltest::play(v, labeltest::Script().key(0, input::letter('s'), input::kCtrl).recording());  // Ctrl+S
    EXPECT_FALSE(v.labeling()->modified());
    saved = v.session()->handLabels();
    EXPECT_EQ(v.log().errorCount(), 0u);
  }
  EXPECT_TRUE(fs::is_regular_file(folder / "labels/hand.label"));
  EXPECT_EQ(io::readManifest(folder / "manifest.json").handLabels, "labels/hand.label");
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open(folder.string());
  ASSERT_TRUE(v.session()->hasHandLabels());
  EXPECT_EQ(v.session()->handLabels().codes, saved.codes);
  EXPECT_EQ(std::size_t(std::count(saved.codes.begin(), saved.codes.end(), label::ghostOf(1))), inCorner(*v.session()));
  EXPECT_FALSE(v.labeling()->modified());
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::None);
}

TEST(LabelingFiles, SaveThenReopenASimulatedTeamKeepsTheLabels) {
  const fs::path dir = labeltest::freshDir("save-sim");
  LabelLayer saved;
  {
    auto backend = makeBackend("osmesa", 640, 480);
    Viewer v(*backend, labeltest::options(dir));
    v.open("sim:lap-laser:1");
    labelCorner(v, label::kStatic, input::k0);
    EXPECT_TRUE(v.labeling()->save());
    saved = v.session()->handLabels();
    EXPECT_TRUE(fs::is_regular_file(v.labeling()->paths().saved));
    EXPECT_EQ(v.labeling()->paths().saved.parent_path(), dir);
  }
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open("sim:lap-laser:1");
  ASSERT_TRUE(v.session()->hasHandLabels());
  EXPECT_EQ(v.session()->handLabels().codes, saved.codes);
}

TEST(LabelingFiles, ANewerRecoveryFileIsOfferedAndRecovered) {
  const fs::path dir = labeltest::freshDir("recover");
  const fs::path folder = sessionFolder(dir);
  LabelLayer saved, autosaved;
  {
    auto backend = makeBackend("osmesa", 640, 480);
    Viewer v(*backend, labeltest::options(dir));
    v.open(folder.string());
    labelCorner(v, label::kStatic, input::k0);
    ASSERT_TRUE(v.labeling()->save());
    saved = v.session()->handLabels();
    // More work, autosaved (the interval counted from the opening), then a "crash":
    // the viewer goes without saving.
    v.labeling()->selectInBox(Eigen::AlignedBox3f(Eigen::Vector3f(2.5f, 2.5f, -1), Eigen::Vector3f(5, 5, 3)),
                              select::SelectMode::Replace, v.state());
    ASSERT_TRUE(v.labeling()->assign(label::ghostOf(0)));
    v.labeling()->tick(io::LabelAutosave::Clock::now() + std::chrono::hours(1));
    v.labeling()->waitForAutosave();
    EXPECT_EQ(v.labeling()->autosave()->writes(), 1u);
    autosaved = v.session()->handLabels();
    ASSERT_NE(autosaved.codes, saved.codes);
    v.labeling()->answerLeaving(true);  // leave without saving
  }
  const fs::path recovery = io::LabelAutosave::recoveryPathFor(folder);
  ASSERT_TRUE(fs::is_regular_file(recovery));

  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open(folder.string());
  EXPECT_EQ(v.session()->handLabels().codes, saved.codes);  // the saved labels are loaded ...
  ASSERT_EQ(v.labeling()->prompt(), LabelPrompt::Recover);  // ... and the newer autosave offered
  EXPECT_EQ(v.labeling()->recoveryOffer()->file, recovery);
  v.frame({}, 1.0 / 30);  // the prompt is drawn (a modal over the window)
  v.frame({}, 1.0 / 30);
  ASSERT_TRUE(v.labeling()->acceptRecovery());
  EXPECT_EQ(v.session()->handLabels().codes, autosaved.codes);
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::None);
  EXPECT_TRUE(v.labeling()->modified());  // recovered, not yet saved
  // Recovering is one undoable edit back to the saved labels.
  labeltest::play(v, labeltest::Script().key(0, input::letter('z'), input::kCtrl).recording());
  EXPECT_EQ(v.session()->handLabels().codes, saved.codes);
  labeltest::play(v, labeltest::Script().key(0, input::letter('y'), input::kCtrl).recording());
  // Quitting with unsaved labels asks first; saving answers it and removes the recovery file.
  labeltest::play(v, labeltest::Script().key(0, input::letter('q'), input::kCtrl).recording());
  EXPECT_FALSE(v.quitRequested());
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::UnsavedBeforeLeaving);
  ASSERT_TRUE(v.labeling()->save());
  auto resume = v.labeling()->answerLeaving(true);
  ASSERT_TRUE(resume);
  EXPECT_EQ(*resume, "quit");
  EXPECT_FALSE(fs::exists(recovery));
  EXPECT_EQ(io::readLabelFile(folder / "labels/hand.label", v.session()->pointCount()).codes, autosaved.codes);
}

TEST(LabelingFiles, ADeclinedRecoveryIsRemovedAndAnOlderOneNotOffered) {
  const fs::path dir = labeltest::freshDir("decline");
  const fs::path folder = sessionFolder(dir);
  const fs::path recovery = io::LabelAutosave::recoveryPathFor(folder);
  const std::size_t n = io::loadSession(folder.string()).pointCount();
  io::writeLabelFile(recovery, LabelLayer{std::vector<LabelCode>(n, label::kStatic)});
  {
    auto backend = makeBackend("osmesa", 640, 480);
    Viewer v(*backend, labeltest::options(dir));
    v.open(folder.string());
    ASSERT_EQ(v.labeling()->prompt(), LabelPrompt::Recover);  // no saved labels: any recovery file is newer
    v.labeling()->declineRecovery();
    EXPECT_FALSE(fs::exists(recovery));
    EXPECT_FALSE(v.session()->hasHandLabels());
  }
  // A recovery file older than the saved labels is not offered.
  io::writeLabelFile(recovery, LabelLayer{std::vector<LabelCode>(n, label::kStatic)});
  fs::last_write_time(recovery, fs::file_time_type::clock::now() - std::chrono::hours(2));
  {
    auto backend = makeBackend("osmesa", 640, 480);
    Viewer v(*backend, labeltest::options(dir));
    v.open(folder.string());
    labelCorner(v, label::kStatic, input::k0);
    ASSERT_TRUE(v.labeling()->save());
  }
  io::writeLabelFile(recovery, LabelLayer{std::vector<LabelCode>(n, label::kStatic)});
  fs::last_write_time(recovery, fs::file_time_type::clock::now() - std::chrono::hours(2));
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open(folder.string());
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::None);
}

TEST(LabelingFiles, ExportImportRoundTripsAndAWrongCountIsRefused) {
  const fs::path dir = labeltest::freshDir("exchange");
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open("sim:lap-laser:1");
  labelCorner(v, label::ghostOf(1), input::k2);
  const LabelLayer labeled = v.session()->handLabels();
  for (const char* name : {"out.label", "out.pcd"}) {
    ASSERT_TRUE(v.labeling()->exportLabels(dir / name));
    v.labeling()->clearSelection(v.state());
    v.labeling()->invertSelection(v.state());  // every point
    labeltest::play(v, labeltest::Script().key(0, input::kBackspace, input::kCtrl).recording());  // all unknown
    ASSERT_EQ(std::count(v.session()->handLabels().codes.begin(), v.session()->handLabels().codes.end(), label::kUnknown),
              std::ptrdiff_t(v.session()->pointCount()));
    ASSERT_TRUE(v.labeling()->importLabels(dir / name));
    EXPECT_EQ(v.session()->handLabels().codes, labeled.codes) << name;
  }
  io::writeLabelFile(dir / "short.label", LabelLayer{std::vector<LabelCode>(10, label::kStatic)});
  const std::size_t errors = v.log().errorCount();
  EXPECT_FALSE(v.labeling()->importLabels(dir / "short.label"));
  EXPECT_EQ(v.log().errorCount(), errors + 1);
  EXPECT_EQ(v.session()->handLabels().codes, labeled.codes);
}

TEST(LabelingFiles, OpeningAnotherSessionStartsWithNoSelectionAndAsksAboutUnsavedLabels) {
  const auto dir = labeltest::freshDir("reopen");
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open("sim:lap-laser:1");
  v.labeling()->selectInBox(Eigen::AlignedBox3f(Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(1, 1, 3)),
                            select::SelectMode::Replace, v.state());
  ASSERT_GT(v.state().selectedPoints.size(), 0u);
  v.open("sim:lap-laser:2");  // nothing labeled: no question asked
  v.frame({}, 1.0 / 30);
  EXPECT_EQ(v.labeling()->selection().count(), 0u);
  EXPECT_TRUE(v.state().selectedPoints.empty());
  // With unsaved labels, opening asks first and keeps the session until answered.
  v.labeling()->selectInBox(Eigen::AlignedBox3f(Eigen::Vector3f(0, 0, -1), Eigen::Vector3f(1, 1, 3)),
                            select::SelectMode::Replace, v.state());
  ASSERT_TRUE(v.labeling()->assign(label::kStatic));
  const Session* before = v.session();
  v.open("sim:lap-laser:1");
  EXPECT_EQ(v.session(), before);
  EXPECT_EQ(v.labeling()->prompt(), LabelPrompt::UnsavedBeforeLeaving);
  auto resume = v.labeling()->answerLeaving(true);
  ASSERT_TRUE(resume);
  EXPECT_EQ(*resume, "sim:lap-laser:1");
}

TEST(LabelingFiles, WithoutALabelsFolderASimulatedTeamKeepsNoFiles) {
  // Offscreen runs (render --ui, replays) pass no labels folder: nothing is read or written
  // for a simulated team, so no saved labels leak into their images.
  const fs::path dir = labeltest::freshDir("no-folder");
  ViewerOptions o = labeltest::options(dir);
  o.labelsDir.clear();
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, o);
  v.open("sim:lap-laser:1");
  EXPECT_TRUE(v.labeling()->paths().saved.empty());
  EXPECT_EQ(v.labeling()->autosave(), nullptr);
  labelCorner(v, label::kStatic, input::k0);
  const std::size_t warnings = v.log().entries().size();
  EXPECT_FALSE(v.labeling()->save());
  EXPECT_GT(v.log().entries().size(), warnings);
  v.labeling()->tick(io::LabelAutosave::Clock::now() + std::chrono::hours(1));
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_TRUE(v.labeling()->modified());
}

TEST(LabelingFiles, TheExchangePathIsEachSessionsOwn) {
  // (The Labels tab's import/export path was one buffer for the whole program: after opening
  // a second session, Export wrote its labels under the first session's name.)
  const fs::path dir = labeltest::freshDir("exchange-path");
  const fs::path a = dir / "a", b = dir / "b";
  io::writeSession(io::loadSession("sim:lap-laser:1"), a);
  io::writeSession(io::loadSession("sim:lap-laser:2"), b);
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, labeltest::options(dir));
  v.open(a.string());
  ASSERT_NE(v.labeling(), nullptr);
  EXPECT_EQ(v.labeling()->exchangePath(), v.labeling()->exportStem() + ".labels.label");
  EXPECT_NE(v.labeling()->exchangePath().find("a.labels.label"), std::string::npos) << v.labeling()->exchangePath();
  v.labeling()->exchangePath() = (dir / "edited.label").string();
  v.open(b.string());
  v.frame({}, 1.0 / 30);
  ASSERT_NE(v.labeling(), nullptr);
  EXPECT_NE(v.labeling()->exchangePath().find("b.labels.label"), std::string::npos) << v.labeling()->exchangePath();
  ASSERT_TRUE(v.labeling()->exportLabels(v.labeling()->exchangePath()));
  EXPECT_TRUE(fs::is_regular_file(v.labeling()->exchangePath()));
  EXPECT_FALSE(fs::exists(dir / "a.labels.label"));
}

}  // namespace labeling_files_test
