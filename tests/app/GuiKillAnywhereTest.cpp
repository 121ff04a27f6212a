// Kill anywhere, lose nothing, in the GUI: `ghostlab --play` drives the window's own frame
// loop offscreen (OSMesa, no display) through a labeling session on a saved fig8-laser team:
// rectangle strokes in the view, each followed by a label key, with the autosave every
// kAutosaveSeconds so that several autosaves land during the strokes. It is SIGKILLed at a
// seeded random moment (even rounds: a random delay over the whole run, start-up included;
// odd rounds: as the nth autosave's temporary appears, to land inside writes); then GhostLab is started on the same team as a user would after a
// crash: it offers the autosave, Enter recovers it, Ctrl+S saves the hand labels. Each round
// checks, label by label:
//   - the recovery file the kill left is whole: one of the label states the strokes made
//     (never torn, never a mix);
//   - the labels saved after recovery are exactly that recovery file (the last completed
//     autosave), and with no recovery file nothing is restored (no hand labels saved);
//   - no temporary is left beside the team once it has been opened again.
//
// The label states are learned first: the strokes replayed to stroke j, then Ctrl+S, for
// each j. kRounds rounds, each a killed run and a recovery run (two GUI starts).
#include <gtest/gtest.h>

#include <poll.h>
#include <signal.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "core/model/Labels.h"
#include "io/LabelAutosave.h"
#include "io/LabelFile.h"
#include "io/PathOpener.h"
#include "tests/app/CommandRun.h"

namespace {

namespace fs = std::filesystem;
using ghostlab::testing::runGhostlab;
using ghostlab::testing::ScratchDir;
using ghostlab::testing::startGhostlab;

// A round (a killed labeling run, then the start after the crash) takes 2-3 s on 2 busy
// cores, after about 25 s learning the label states: the normal suite runs kRounds (about 2
// minutes; 60 took 3.3 of CI's 60); GHOSTLAB_GUI_KILL_ROUNDS=200 runs the 200 kills issue #20
// asks for (8-10 minutes).
constexpr int kRounds = 40;

int rounds() {
  if (const char* e = std::getenv("GHOSTLAB_GUI_KILL_ROUNDS"); e && std::atoi(e) > 0) return std::atoi(e);
  return kRounds;
}
constexpr const char* kAutosaveSeconds = "0.03";
constexpr int kWidth = 1280, kHeight = 800;  // (the default window: its view holds the team at x 340-880, y 220-690)
constexpr int kStrokes = 6;
constexpr int kIdleFramesBetweenStrokes = 6;

// GLFW's codes (ui/state/InputEvent.h).
constexpr int kPress = 1, kRelease = 0, kCtrl = 2;
constexpr int kKeyS = 83, kKey0 = 48, kKey1 = 49, kEnter = 257, kBackspace = 259;

/// A recording (ui/app/InputRecording's JSON Lines) written frame by frame.
class Script {
 public:
  Script() { lines_.push_back("{\"ghostlab_recording\":1,\"width\":" + std::to_string(kWidth) + ",\"height\":" +
                              std::to_string(kHeight) + ",\"source\":\"\"}"); }
  void idle(int frames) { frame_ += frames; }
  void key(int k, int mods = 0) {
    event("\"e\":\"key\",\"k\":" + std::to_string(k) + ",\"a\":" + std::to_string(kPress) + ",\"m\":" + std::to_string(mods));
    ++frame_;
    event("\"e\":\"key\",\"k\":" + std::to_string(k) + ",\"a\":" + std::to_string(kRelease) + ",\"m\":" + std::to_string(mods));
    ++frame_;
  }
  void move(double x, double y) { event("\"e\":\"move\",\"x\":" + std::to_string(x) + ",\"y\":" + std::to_string(y)); }
  void button(int action) { event("\"e\":\"button\",\"b\":0,\"a\":" + std::to_string(action) + ",\"m\":0"); }
  /// A rectangle drag from (x0, y0) to (x1, y1) over a few frames.
  void drag(double x0, double y0, double x1, double y1) {
    move(x0, y0);
    ++frame_;
    button(kPress);
    ++frame_;
    for (int i = 1; i <= 4; ++i) {
      move(x0 + (x1 - x0) * i / 4, y0 + (y1 - y0) * i / 4);
      ++frame_;
    }
    button(kRelease);
    ++frame_;
  }
  void write(const fs::path& p) const {
    std::ofstream out(p, std::ios::binary);
    for (const auto& l : lines_) out << l << "\n";
    out << "{\"f\":" << frame_ << ",\"e\":\"end\"}\n";
  }

 private:
  void event(const std::string& body) { lines_.push_back("{\"f\":" + std::to_string(frame_) + "," + body + "}"); }
  std::vector<std::string> lines_;
  long frame_ = 0;
};

/// The labeling session: `strokes` rectangle strips across the view, each labelled (ghost
/// of robot 0, static, ghost of robot 1, unknown, ...); then Ctrl+S when `save`.
Script labeling(int strokes, bool save) {
  Script s;
  s.idle(3);
  s.key(kKeyS);  // the rectangle tool
  for (int j = 0; j < strokes; ++j) {
    const double x0 = 380 + 70 * j;  // overlapping strips across the team
    s.drag(x0, 260, x0 + 90, 650);
    switch (j % 4) {
      case 0: s.key(kKey1, kCtrl); break;      // ghost of robot 0
      case 1: s.key(kKey0, kCtrl); break;      // static
      case 2: s.key(kKey1 + 1, kCtrl); break;  // ghost of robot 1
      default: s.key(kBackspace, kCtrl); break;  // unknown
    }
    s.idle(kIdleFramesBetweenStrokes);
  }
  if (save) {
    s.key(kKeyS, kCtrl);
    s.idle(2);
  }
  return s;
}

/// After a crash: Enter answers the recovery prompt (Recover) if there is one; Ctrl+S saves.
Script recovery() {
  Script s;
  s.idle(10);  // (the prompt opens once the team is shown, a few frames after loading)
  s.key(kEnter);
  s.idle(2);
  s.key(kKeyS, kCtrl);
  s.idle(2);
  return s;
}

int runToEnd(const std::vector<std::string>& args) {
  const pid_t pid = startGhostlab(args);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) std::fprintf(stderr, "ghostlab ended by signal %d\n", WTERMSIG(status));
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path scratchBase() {
  std::error_code ec;
  return fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
}

/// A fresh copy of the team, with no labels and no recovery file beside it.
void copyTeam(const fs::path& from, const fs::path& to) {
  fs::remove_all(to);
  fs::remove(ghostlab::io::LabelAutosave::recoveryPathFor(to));
  fs::copy(from, to, fs::copy_options::recursive);
}

/// Temporaries (io/AtomicFile's ".NAME.tmp-XXXXXX") anywhere in `dir`.
int temporariesIn(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) ++n;
  return n;
}

/// The first point where `a` and `b` differ, for the failure message ("" when equal).
std::string firstDifference(const ghostlab::LabelLayer& a, const ghostlab::LabelLayer& b) {
  if (a.codes.size() != b.codes.size()) return "sizes " + std::to_string(a.codes.size()) + " and " + std::to_string(b.codes.size());
  for (std::size_t i = 0; i < a.codes.size(); ++i)
    if (a.codes[i] != b.codes[i])
      return "point " + std::to_string(i) + ": " + std::to_string(int(a.codes[i])) + " vs " + std::to_string(int(b.codes[i]));
  return "";
}

}  // namespace

TEST(KillAnywhere, GuiKilledMidLabelingRestoresTheLastAutosave) {
  ScratchDir dir("guikill");
  const fs::path work = scratchBase() / ("ghostlab-guikill-" + std::to_string(::getpid()));
  fs::create_directories(work);
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(p, ec);
    }
  } cleanup{work};

  const fs::path pristine = work / "pristine";
  const auto sim = runGhostlab("simulate --scenario fig8-laser --seed 1 -o '" + pristine.string() + "'", dir.path);
  ASSERT_EQ(sim.code, 0) << sim.err;
  const fs::path team = work / "team";
  const fs::path recoveryFile = ghostlab::io::LabelAutosave::recoveryPathFor(team);
  const fs::path savedLabels = team / "labels" / "hand.label";
  const fs::path shot = dir.path / "shot.png";  // (outside `work`, where temporaries are counted)
  const fs::path killScript = work / "labeling.jsonl", recoverScript = work / "recover.jsonl";
  labeling(kStrokes, false).write(killScript);
  recovery().write(recoverScript);
  auto play = [&](const fs::path& script) {
    return std::vector<std::string>{"--play", script.string(), team.string(), "--screenshot", shot.string(),
                                    "--autosave", kAutosaveSeconds};
  };

  // The label states the strokes make: after stroke j (j = 1..kStrokes), saved with Ctrl+S.
  std::vector<ghostlab::LabelLayer> states;
  const std::size_t points = ghostlab::io::openPath(pristine).pointCount();
  ASSERT_GT(points, 0u);
  for (int j = 1; j <= kStrokes; ++j) {
    copyTeam(pristine, team);
    const fs::path script = work / ("states-" + std::to_string(j) + ".jsonl");
    labeling(j, true).write(script);
    ASSERT_EQ(runToEnd(play(script)), 0) << "the labeling of " << j << " strokes failed";
    ASSERT_TRUE(fs::is_regular_file(savedLabels)) << "Ctrl+S after " << j << " strokes saved no labels";
    states.push_back(ghostlab::io::readLabelFile(savedLabels, points));
    ASSERT_EQ(temporariesIn(work / "team"), 0);
    if (j > 1) {  // (braced: gtest's ASSERT_ macros end in an if/else)
      ASSERT_NE(states[j - 1].codes, states[j - 2].codes) << "stroke " << j << " changed no label";
    }
  }

  // How long the unsaved labeling takes to the end (the kills land in [0, 1.1 T)).
  copyTeam(pristine, team);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(runToEnd(play(killScript)), 0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(fs::is_regular_file(recoveryFile)) << "the labeling wrote no autosave";
  EXPECT_EQ(ghostlab::io::readLabelFile(recoveryFile, points).codes, states.back().codes)
      << "the last autosave of a run to the end is not the last labels";

  std::mt19937 rng(20261221u);
  std::uniform_real_distribution<double> delay(0.0, 1.1 * seconds);
  int duringWrite = 0, between = 0, finishedFirst = 0, restored = 0, nothing = 0;
  std::vector<int> stateSeen(states.size(), 0);
  const int total = rounds();
  for (int round = 0; round < total; ++round) {
    copyTeam(pristine, team);
    // Even rounds: killed after a random delay. Odd rounds: killed as the nth autosave's
    // temporary appears (inotify), so that kills land inside writes, which take well under a
    // millisecond of the run's seconds.
    const bool atWrite = round % 2 == 1;
    const double wait = delay(rng);
    const int nth = std::uniform_int_distribution<int>(1, kStrokes)(rng);
    const std::string what = "round " + std::to_string(round) +
                             (atWrite ? " (killed as autosave " + std::to_string(nth) + " began)"
                                      : " (killed after " + std::to_string(wait) + " s)");
    int watch = -1;
    if (atWrite) {
      watch = ::inotify_init1(IN_CLOEXEC | IN_NONBLOCK);
      ASSERT_GE(watch, 0);
      ASSERT_GE(::inotify_add_watch(watch, work.c_str(), IN_CREATE), 0);
    }
    const pid_t pid = startGhostlab(play(killScript));
    int status = 0;
    bool exited = false;
    if (atWrite) {
      int seen = 0;
      while (seen < nth && !exited) {
        pollfd pfd{watch, POLLIN, 0};
        if (::poll(&pfd, 1, 50) > 0) {
          alignas(inotify_event) char buf[4096];
          const ssize_t n = ::read(watch, buf, sizeof buf);
          for (ssize_t off = 0; off < n;) {
            const auto* ev = reinterpret_cast<const inotify_event*>(buf + off);
            if (ev->len && std::string(ev->name).find(".recovery.label.tmp-") != std::string::npos && ++seen == nth) {
              ::kill(pid, SIGKILL);
              break;
            }
            off += ssize_t(sizeof(inotify_event) + ev->len);
          }
        }
        if (seen < nth) exited = ::waitpid(pid, &status, WNOHANG) == pid;
      }
      ::close(watch);
    } else {
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
      exited = ::waitpid(pid, &status, WNOHANG) == pid;
    }
    if (exited) {
      ++finishedFirst;
      ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << what << ": the labeling failed on its own";
    } else {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      // An autosave's temporary beside the team: the kill came after it was made and before
      // its rename, during the write.
      if (temporariesIn(work) > 0) ++duringWrite;
      else ++between;
    }

    // What the last completed autosave holds: one of the states, whole.
    std::optional<ghostlab::LabelLayer> autosaved;
    if (fs::exists(recoveryFile)) {
      ASSERT_EQ(fs::file_size(recoveryFile), points * 4) << what << ": a torn autosave (4 bytes a point)";
      autosaved = ghostlab::io::readLabelFile(recoveryFile, points);
      bool known = false;
      for (std::size_t s = 0; s < states.size(); ++s)
        if (autosaved->codes == states[s].codes) {
          ++stateSeen[s];
          known = true;
        }
      ASSERT_TRUE(known) << what << ": the autosave holds labels no stroke made (a partial autosave)";
    }

    // The restart after the crash: recover (Enter), save (Ctrl+S).
    ASSERT_EQ(runToEnd(play(recoverScript)), 0) << what << ": the start after the crash failed";
    if (autosaved) {
      ASSERT_TRUE(fs::is_regular_file(savedLabels)) << what << ": the autosave was not restored";
      const ghostlab::LabelLayer recovered = ghostlab::io::readLabelFile(savedLabels, points);
      ASSERT_EQ(firstDifference(recovered, *autosaved), "") << what << ": the restored labels differ from the autosave";
      EXPECT_FALSE(fs::exists(recoveryFile)) << what << ": the recovery file outlived the save";
      ++restored;
    } else {
      EXPECT_FALSE(fs::exists(savedLabels)) << what << ": labels restored with no autosave to restore";
      ++nothing;
    }
    ASSERT_EQ(temporariesIn(work), 0) << what << ": a temporary left after the team was opened again";
  }

  std::printf("GUI killed mid-labeling: %d rounds, %d kills (%d during an autosave write, %d between), %d finished first; "
              "recoveries: %d restored the labels, %d had nothing to restore; one labeling run %.2f s\n",
              total, duringWrite + between, duringWrite, between, finishedFirst, restored, nothing, seconds);
  std::printf("autosaves found after a kill, by strokes done:");
  for (std::size_t s = 0; s < stateSeen.size(); ++s) std::printf(" %zu:%d", s + 1, stateSeen[s]);
  std::printf("\n");
  EXPECT_EQ(restored + nothing, total);
  EXPECT_GT(restored, 0);
  EXPECT_GT(nothing, 0);
  EXPECT_GT(duringWrite + between, total / 2);
  EXPECT_GT(duringWrite, 0) << "no kill landed inside an autosave write";
}
