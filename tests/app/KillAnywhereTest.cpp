// Kill anywhere, lose nothing: `ghostlab` is killed with SIGKILL at random moments while it
// writes a session (with hand labels), exports a ROS 1 bag and an MCAP log, and writes a
// filter's output; afterwards every file it was writing is the old one or the new one,
// byte for byte, never torn. Then a full disk (a 1 MB tmpfs) and a read-only folder: the
// write fails with one message naming the output, and the old file stays.
//
// Each workload first writes the "old" output (from team A) and the "new" one (from team B)
// to learn both, and how long the write takes (T). Each round puts the old output back,
// starts the write of the new one and kills it after a random delay in [0, 1.5 T) (seeded,
// so a failure is reproducible). 4 workloads x 50 rounds: 200 kills.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/model/Session.h"
#include "io/PathOpener.h"
#include "io/SessionWriter.h"
#include "tests/app/CommandRun.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace kill_anywhere_test {

namespace {

namespace fs = std::filesystem;
using ghostlab::testing::CommandRun;
using ghostlab::testing::runGhostlab;
using ghostlab::testing::ScratchDir;
using ghostlab::testing::startGhostlab;
using ghostlab::testing::slurp;

constexpr int kRounds = 50;

/// An atomic write's temporary (io/AtomicFile: ".NAME.tmp-XXXXXX", or "NAME.tmp-XXXXXX" for
/// a folder), which a kill may leave behind: hidden, never taken for the output.
bool isTemporary(const fs::path& p) { return p.filename().string().find(".tmp-") != std::string::npos; }

/// Every regular file under `p` (or `p` itself), by path relative to `p`, with its bytes;
/// `strays` counts the temporaries left inside.
std::map<std::string, std::string> contents(const fs::path& p, int* strays = nullptr) {
  std::map<std::string, std::string> files;
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) {
    files[""] = slurp(p);
  } else if (fs::is_directory(p, ec)) {
    for (const auto& e : fs::recursive_directory_iterator(p)) {
      if (!e.is_regular_file()) continue;
      if (isTemporary(e.path())) {
        if (strays) ++*strays;
        continue;
      }
      files[fs::relative(e.path(), p).string()] = slurp(e.path());
    }
  }
  return files;
}

/// Where the kill rounds write: a tmpfs when there is one (the rounds test what a killed
/// process leaves, which a page cache holds as a disk does; fsync on tmpfs costs nothing,
/// so 200 rounds take seconds, not minutes).
fs::path scratchBase() {
  std::error_code ec;
  return fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
}

void copyOver(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  if (fs::is_directory(from)) fs::copy(from, to, fs::copy_options::recursive);
  else fs::copy_file(from, to);
}

struct Workload {
  const char* name;
  std::vector<std::string> args;  // {IN} and {OUT} are replaced
  const char* out;                // the output's name: a file or a folder
  bool wholeFolder;               // the folder is one thing (a session): all old or all new
};

std::vector<std::string> argsFor(const Workload& w, const fs::path& in, const fs::path& out) {
  std::vector<std::string> a;
  for (const std::string& s : w.args) a.push_back(s == "{IN}" ? in.string() : s == "{OUT}" ? out.string() : s);
  return a;
}

/// Two saved teams with hand labels, made once for every case.
class KillAnywhere : public ::testing::TestWithParam<Workload> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new ScratchDir("kill");
    work_ = scratchBase() / ("ghostlab-kill-" + std::to_string(::getpid()));
    fs::create_directories(work_);
    for (const char* seed : {"1", "2"}) {
      const fs::path team = dir_->path / (std::string("team") + seed);
      const CommandRun r = runGhostlab(std::string("simulate --scenario lap-laser --seed ") + seed + " -o '" + team.string() + "'",
                                       dir_->path);
      ASSERT_EQ(r.code, 0) << r.err;
      ghostlab::Session s = ghostlab::io::openPath(team);
      ghostlab::LabelLayer hand;
      hand.codes.assign(s.pointCount(), ghostlab::label::kUnknown);
      for (std::size_t i = 0; i < hand.codes.size(); i += 7) hand.codes[i] = ghostlab::label::kStatic;
      s.setHandLabels(std::move(hand));
      ghostlab::io::writeSession(s, team);
    }
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(work_, ec);
    delete dir_;
    dir_ = nullptr;
  }
  static ScratchDir* dir_;
  static fs::path work_;
};
ScratchDir* KillAnywhere::dir_ = nullptr;
fs::path KillAnywhere::work_;

TEST_P(KillAnywhere, EveryFileIsTheOldOrTheNewOne) {
  const Workload& w = GetParam();
  const fs::path work = work_ / w.name;
  fs::create_directories(work);
  const fs::path teamA = dir_->path / "team1", teamB = dir_->path / "team2";
  const fs::path refOld = work / "ref-old", refNew = work / "ref-new", target = work / "out";
  ASSERT_EQ(runGhostlab("--version", work).code, 0);  // (warms the page cache for the binary)
  auto run = [&](const fs::path& in, const fs::path& out) {
    const pid_t pid = startGhostlab(argsFor(w, in, out));
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  fs::create_directories(refOld);
  fs::create_directories(refNew);
  ASSERT_EQ(run(teamA, refOld / w.out), 0);
  // The write's duration T: the fastest of three runs, since on a shared machine one run
  // can take twice the next (a T measured in a busy moment put most kills after the end).
  double seconds = 1e9;
  for (int i = 0; i < 3; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(run(teamB, refNew / w.out), 0);
    seconds = std::min(seconds, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const auto oldFiles = contents(refOld / w.out), newFiles = contents(refNew / w.out);
  ASSERT_FALSE(oldFiles.empty());
  ASSERT_NE(oldFiles, newFiles) << "the two teams must write different outputs";

  std::mt19937 rng(20261220u + std::uint32_t(std::hash<std::string>{}(w.name)));
  std::uniform_real_distribution<double> delay(0.0, 1.5 * seconds);
  int killedRunning = 0, finishedFirst = 0, old = 0, fresh = 0, mixedFiles = 0, strays = 0;
  for (int round = 0; round < kRounds; ++round) {
    fs::remove_all(target);
    fs::create_directories(target);
    copyOver(refOld / w.out, target / w.out);
    const double wait = delay(rng);
    const pid_t pid = startGhostlab(argsFor(w, teamB, target / w.out));
    std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      ++finishedFirst;
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "round " << round << ": the write failed on its own";
    } else {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      ++killedRunning;
    }
    // What the killed write left: the output, and maybe a stray temporary beside it.
    for (const auto& e : fs::directory_iterator(target))
      if (e.path().filename() != w.out) ++strays;
    const auto now = contents(target / w.out, &strays);
    if (now == oldFiles) {
      ++old;
    } else if (now == newFiles) {
      ++fresh;
    } else {
      ASSERT_FALSE(w.wholeFolder) << "round " << round << " (killed after " << wait << " s): the folder is neither the old nor the new one";
      // A folder of separate outputs (a filter's kept.pcd, mask.label, params.json): each
      // file must still be whole, the old or the new one.
      ASSERT_EQ(now.size(), oldFiles.size()) << "round " << round << ": a file is missing";
      for (const auto& [name, bytes] : now) {
        const bool whole = bytes == oldFiles.at(name) || bytes == newFiles.at(name);
        ASSERT_TRUE(whole) << "round " << round << " (killed after " << wait << " s): " << name << " is torn";
      }
      ++mixedFiles;
    }
  }
  std::printf("[ kill ] %s: %d rounds, write %.2f s; killed while running %d, finished first %d; "
              "left old %d, new %d, files of both %d; stray temporaries %d\n",
              w.name, kRounds, seconds, killedRunning, finishedFirst, old, fresh, mixedFiles, strays);
  RecordProperty("killed_running", killedRunning);
  RecordProperty("old", old);
  RecordProperty("new", fresh);
  EXPECT_EQ(old + fresh + mixedFiles, kRounds);
  // Kills fall in [0, 1.5 T): two in three land while the write runs when the machine is as
  // fast as it was for T, more when it is slower. A quarter is the least that still tests it.
  EXPECT_GE(killedRunning, kRounds / 4) << "too few kills landed while the write ran";
}

INSTANTIATE_TEST_SUITE_P(
    Writes, KillAnywhere,
    ::testing::Values(Workload{"session", {"export", "{IN}", "--format", "session", "-o", "{OUT}"}, "session", true},
                      Workload{"rosbag", {"export", "{IN}", "--format", "rosbag", "-o", "{OUT}"}, "team.bag", false},
                      Workload{"mcap", {"export", "{IN}", "--format", "mcap", "-o", "{OUT}"}, "team.mcap", false},
                      Workload{"filter", {"filter", "{IN}", "-o", "{OUT}"}, "filtered", false}),
    [](const ::testing::TestParamInfo<Workload>& info) { return std::string(info.param.name); });

/// A tmpfs of `bytes` mounted at `dir` for one test (root with CAP_SYS_ADMIN, as CI runs).
class SmallDisk {
 public:
  SmallDisk(const fs::path& dir, std::size_t bytes) : dir_(dir) {
    fs::create_directories(dir);
    const std::string opts = "size=" + std::to_string(bytes);
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, opts.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool makeReadOnly() { return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0; }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

struct RefusedWrite {
  const char* format;
  const char* out;
};

class FullOrReadOnlyDisk : public ::testing::TestWithParam<RefusedWrite> {};

/// The old output on a disk with room for it and a little more: writing the new one beside
/// it (as every atomic write does) runs out of space. Then the same disk read-only.
TEST_P(FullOrReadOnlyDisk, TheWriteFailsWithOneMessageAndTheOldFileStays) {
  const RefusedWrite& w = GetParam();
  ScratchDir dir("disk");
  for (const char* seed : {"1", "2"}) {
    const CommandRun r = runGhostlab(std::string("simulate --scenario lap-laser --seed ") + seed + " -o " + dir / (std::string("team") + seed), dir.path);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  ASSERT_EQ(runGhostlab(std::string("export ") + dir / "team1" + " --format " + w.format + " -o " + dir / w.out, dir.path).code, 0);
  const auto old = contents(dir.path / w.out);
  std::size_t oldBytes = 0;
  for (const auto& [name, bytes] : old) oldBytes += bytes.size();
  for (bool readOnly : {false, true}) {
    SCOPED_TRACE(readOnly ? "read-only" : "full");
    const fs::path disk = dir.path / (readOnly ? "ro" : "full");
    SmallDisk small(disk, oldBytes + oldBytes / 8 + (64 << 10));
    if (!small.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (needs root with CAP_SYS_ADMIN): " << std::strerror(errno);
    copyOver(dir.path / w.out, disk / w.out);
    if (readOnly) {
      ASSERT_TRUE(small.makeReadOnly()) << std::strerror(errno);
    }
    const CommandRun r = runGhostlab(std::string("export ") + dir / "team2" + " --format " + w.format + " -o " + (disk / w.out).string(), dir.path);
    EXPECT_NE(r.code, 0);
    // One line, naming the output and the system's reason.
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find((disk / w.out).string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(readOnly ? "Read-only file system" : "No space left on device"), std::string::npos) << r.err;
    EXPECT_TRUE(contents(disk / w.out) == old) << "the old output must stay as it was";
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(disk)) entries += e.path().filename() != w.out;
    EXPECT_EQ(entries, 0u) << "a failed write leaves no temporary behind";
  }
}

INSTANTIATE_TEST_SUITE_P(Writes, FullOrReadOnlyDisk,
                         ::testing::Values(RefusedWrite{"mcap", "team.mcap"}, RefusedWrite{"rosbag", "team.bag"},
                                           RefusedWrite{"session", "session"}),
                         [](const ::testing::TestParamInfo<RefusedWrite>& info) { return std::string(info.param.format); });

}  // namespace

}  // namespace kill_anywhere_test
