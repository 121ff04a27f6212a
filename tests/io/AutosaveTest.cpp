// Autosave timing, the recovery offer, and saves interrupted between the temporary write
// and the rename.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "io/AtomicFile.h"
#include "io/LabelAutosave.h"
#include "io/LabelExchange.h"
#include "io/LabelFile.h"
#include "tests/io/TempDir.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace autosave_test {

using namespace ghostlab;
using namespace ghostlab::io;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {
LabelLayer layer(std::initializer_list<int> v) {
  LabelLayer l;
  for (int c : v) l.codes.push_back(LabelCode(c));
  return l;
}
std::size_t entries(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}
}  // namespace

TEST(Autosave, WritesEveryIntervalOnlyWhenLabelsChanged) {
  test::TempDir dir;
  const fs::path session = dir / "team.session";
  fs::create_directories(session);
  const auto t0 = LabelAutosave::Clock::time_point{} + 1000s;
  LabelAutosave autosave(session, 10s, t0);
  EXPECT_EQ(autosave.recoveryPath(), dir / "team.session.recovery.label");
  EXPECT_EQ(LabelAutosave::recoveryPathFor(dir.path() / "team.session/"), autosave.recoveryPath());

  EXPECT_FALSE(autosave.tick(t0 + 5s, 1, layer({1, 0, 2})));   // too early
  EXPECT_TRUE(autosave.tick(t0 + 10s, 1, layer({1, 0, 2})));
  ASSERT_TRUE(autosave.wait());
  EXPECT_EQ(readLabelFile(autosave.recoveryPath(), 3).codes, layer({1, 0, 2}).codes);
  EXPECT_FALSE(autosave.tick(t0 + 25s, 1, layer({1, 0, 2})));  // unchanged revision
  EXPECT_FALSE(autosave.tick(t0 + 15s, 2, layer({1, 1, 2})));  // changed, but within the interval
  EXPECT_TRUE(autosave.tick(t0 + 26s, 2, layer({1, 1, 2})));
  ASSERT_TRUE(autosave.wait());
  EXPECT_EQ(readLabelFile(autosave.recoveryPath(), 3).codes, layer({1, 1, 2}).codes);
  EXPECT_EQ(autosave.writes(), 2u);

  // A proper save removes the recovery file; the same revision is not autosaved again.
  autosave.savedAt(2);
  EXPECT_FALSE(fs::exists(autosave.recoveryPath()));
  EXPECT_FALSE(autosave.tick(t0 + 100s, 2, layer({1, 1, 2})));
  EXPECT_THROW(LabelAutosave(session, 0ms), std::invalid_argument);
}

TEST(Autosave, FailedWriteIsReportedAndRetried) {
  test::TempDir dir;
  const auto t0 = LabelAutosave::Clock::time_point{} + 1000s;
  LabelAutosave autosave(dir / "missing" / "team.session", 1s, t0);
  EXPECT_TRUE(autosave.tick(t0 + 1s, 7, layer({1})));
  EXPECT_FALSE(autosave.wait());
  EXPECT_NE(autosave.lastError().find("team.session.recovery.label"), std::string::npos) << autosave.lastError();
  EXPECT_TRUE(autosave.tick(t0 + 2s, 7, layer({1})));  // the same revision is tried again
  EXPECT_FALSE(autosave.wait());
}

TEST(Autosave, RecoveryOfferedOnlyWhenNewerThanSavedLabels) {
  test::TempDir dir;
  const fs::path session = dir / "team.session";
  const fs::path saved = session / "labels" / "hand.label";
  fs::create_directories(saved.parent_path());
  EXPECT_FALSE(findRecovery(session, saved));  // no recovery file

  writeLabelFile(LabelAutosave::recoveryPathFor(session), layer({2, 2, 1}));
  auto offer = findRecovery(session, saved);  // no saved labels at all
  ASSERT_TRUE(offer);
  EXPECT_EQ(recoverLabels(*offer, 3).codes, layer({2, 2, 1}).codes);
  EXPECT_THROW(recoverLabels(*offer, 4), std::runtime_error);

  writeLabelFile(saved, layer({1, 1, 1}));
  const auto now = fs::file_time_type::clock::now();
  fs::last_write_time(saved, now);
  fs::last_write_time(offer->file, now - 60s);
  EXPECT_FALSE(findRecovery(session, saved));  // saved later than the autosave: nothing to offer
  fs::last_write_time(offer->file, now + 60s);
  EXPECT_TRUE(findRecovery(session, saved));   // autosaved after the last save: offer it
  discardRecovery(session);
  EXPECT_FALSE(findRecovery(session, saved));
}

TEST(Autosave, InterruptedSaveLeavesThePreviousFileIntact) {
  test::TempDir dir;
  const fs::path target = dir / "hand.label";
  exportLabels(target, FusedCloud{{0, 0, 0, 1, 1, 1, 2, 2, 2}, {}, {}}, layer({1, 2, 3}));

  // In process: the writer fails after writing the temporary, before the rename.
  try {
    AtomicFile f(target);
    const std::uint32_t junk[3] = {9, 9, 9};
    f.write(junk, sizeof junk);
    throw std::runtime_error("simulated failure before rename");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(importLabels(target, 3).codes, layer({1, 2, 3}).codes);
  EXPECT_EQ(entries(dir.path()), 1u);  // the temporary was removed

  // A crash: a child process writes the new labels to the temporary and is killed before
  // the rename. The previous file is whole; at worst a stray temporary remains.
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile f(target);
    const std::uint32_t next[3] = {0, 0, 0};
    f.write(next, sizeof next);
    ::kill(::getpid(), SIGKILL);
    ::_exit(3);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(importLabels(target, 3).codes, layer({1, 2, 3}).codes);
  EXPECT_EQ(entries(dir.path()), 2u);  // hand.label and the stray .hand.label.tmp-XXXXXX

  // The recovery file of an autosave killed mid-write is the previous autosave.
  const fs::path session = dir / "s";
  writeLabelFile(LabelAutosave::recoveryPathFor(session), layer({4, 4, 4}));
  const pid_t child2 = ::fork();
  ASSERT_GE(child2, 0);
  if (child2 == 0) {
    AtomicFile f(LabelAutosave::recoveryPathFor(session));
    f.write("partial", 7);
    ::kill(::getpid(), SIGKILL);
    ::_exit(3);
  }
  ASSERT_EQ(::waitpid(child2, &status, 0), child2);
  const auto offer = findRecovery(session, session / "labels" / "hand.label");
  ASSERT_TRUE(offer);
  EXPECT_EQ(recoverLabels(*offer, 3).codes, layer({4, 4, 4}).codes);
}

// An autosave killed between its temporary and the rename leaves ".NAME.recovery.label.tmp-
// XXXXXX" beside the session; opening the session again (a new LabelAutosave) removes it,
// and only it: the recovery file, the other files and other targets' temporaries stay.
TEST(Autosave, OpeningAgainRemovesTheTemporaryOfAKilledAutosave) {
  test::TempDir dir;
  const fs::path session = dir / "s";
  const fs::path recovery = LabelAutosave::recoveryPathFor(session);
  writeLabelFile(recovery, layer({4, 4, 4}));
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    AtomicFile f(recovery);
    f.write("partial", 7);
    ::kill(::getpid(), SIGKILL);
    ::_exit(3);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  std::ofstream(dir / ".other.label.tmp-abcdef") << "another target's";
  std::ofstream(dir / ".s.recovery.label.tmp-notmine") << "not mkostemp's";
  ASSERT_EQ(entries(dir.path()), 4u);

  LabelAutosave reopened(session, 10s);
  EXPECT_EQ(entries(dir.path()), 3u);
  EXPECT_TRUE(fs::exists(dir / ".other.label.tmp-abcdef"));
  EXPECT_TRUE(fs::exists(dir / ".s.recovery.label.tmp-notmine"));
  EXPECT_EQ(readLabelFile(recovery, 3).codes, layer({4, 4, 4}).codes);
  EXPECT_EQ(removeStrayTemporaries(recovery), 0u);
}

}  // namespace autosave_test
