// Live ROS 2 robots into the window over the Foxglove WebSocket protocol on loopback: the
// lap-stereo-large team (about 2.3 M points, 4 stereo robots) published by the reference
// server (tests/node/foxglove_team_server.mjs: @foxglove/ws-protocol's FoxgloveServer on
// `ws`, CDR by @foxglove/rosmsg2-serialization) at its recorded rate sped up to 1.5 M
// points/s, or as fast as it goes; the viewer connects as the Connect tab's button does
// (FoxgloveClient, CDR decoding, LiveIngest, the incremental scene refresh) and renders
// offscreen at 1280x800 while the camera moves. Issue 17's target: >= 1 M points/s while
// the window keeps >= 10 frames/s. The server is a Node process on the same 2 cores.
// Counters: ingest_points_per_s (points fused after the first frame / the time from the
// first frame shown to the last), fps (window frames over that span), worst_frame_ms,
// dropped (messages the bounded queue dropped). Needs `npm ci` in tests/node (the README's
// test command runs it); without it the rows say so and are skipped.
#if GHOSTLAB_WITH_UI
#include <benchmark/benchmark.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/bench/BenchData.h"
#include "io/SessionWriter.h"
#include "ui/state/AppState.h"
#include "ui/app/LiveBinding.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

extern char** environ;

namespace {
using namespace ghostlab;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

const fs::path& teamSession() {
  static const fs::path p = [] {
    const fs::path dir = fs::temp_directory_path() / "ghostlab-bench-foxglove" / "lap-stereo-large";
    fs::remove_all(dir);
    fs::create_directories(dir.parent_path());
    io::writeSession(bench::stereoLarge(), dir);
    return dir;
  }();
  return p;
}

bool logSays(const fs::path& log, const char* what) {
  std::ifstream in(log);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str().find(what) != std::string::npos;
}

/// The reference server as a child process, stopped when this goes.
class NodeServer {
 public:
  NodeServer(const std::vector<std::string>& args, const fs::path& log) : log_(log) {
    std::vector<std::string> argv{"node", std::string(GHOSTLAB_NODE_TOOLS) + "/foxglove_team_server.mjs"};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    if (posix_spawnp(&pid_, "node", &fa, nullptr, cargv.data(), environ) != 0) pid_ = -1;
    posix_spawn_file_actions_destroy(&fa);
  }
  ~NodeServer() {
    if (pid_ <= 0) return;
    kill(pid_, SIGTERM);
    waitpid(pid_, nullptr, 0);
  }
  bool running() const { return pid_ > 0 && waitpid(pid_, nullptr, WNOHANG) == 0; }
  /// Waits (up to `seconds`) for "listening" in the server's log.
  bool awaitListening(double seconds) const {
    const auto end = Clock::now() + std::chrono::duration<double>(seconds);
    while (Clock::now() < end && running()) {
      if (logSays(log_, "listening")) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }

 private:
  fs::path log_;
  pid_t pid_ = -1;
};

/// A loopback port nobody listens on: the one the kernel picks for a socket bound to 0.
int freePort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t n = sizeof a;
  const bool ok = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&a), &n) == 0;
  close(fd);
  return ok ? int(ntohs(a.sin_port)) : 8765;
}


/// `rate`: points per second the server aims at (0: as fast as it goes).
void BM_FoxgloveIntoWindow(benchmark::State& st, double rate) {
  if (!fs::exists(fs::path(GHOSTLAB_NODE_TOOLS) / "node_modules" / "@foxglove" / "ws-protocol")) {
    st.SkipWithError("tests/node/node_modules is missing: run `npm ci` in tests/node (the README's test command does)");
    return;
  }
  const Session& team = bench::stereoLarge();
  const std::size_t total = team.pointCount();
  const double duration = team.frames().back().meta.stamp - team.frames().front().meta.stamp;
  const double speed = rate > 0 ? rate * duration / double(total) : 0.0;
  double ingest = 0, fps = 0, span = 0, worst = 0, dropped = 0;
  for (auto _ : st) {
    const int port = freePort();
    const fs::path log = teamSession().parent_path() / "server.log";
    NodeServer server({teamSession().string(), "--port", std::to_string(port), "--speed", std::to_string(speed)}, log);
    if (!server.awaitListening(120)) {
      st.SkipWithError("the Foxglove test server did not start (see its log in the temp folder ghostlab-bench-foxglove)");
      return;
    }
    auto backend = ui::makeBackend("osmesa", 1280, 800);
    ui::AppState app;
    app.panels.right = true;
    app.rightTab = ui::RightTab::Connect;
    ui::ViewerOptions o;
    o.recentFile = "-";
    ui::Viewer v(*backend, o, app);
    ui::ConnectTab& tab = v.live().tab;
    tab.transport = ui::LiveTransport::FoxgloveBridge;
    std::snprintf(tab.bridgeUrl, sizeof tab.bridgeUrl, "ws://127.0.0.1:%d", port);
    tab.connectRequested = true;
    v.frame({}, 1.0 / 30);
    Clock::time_point t0{}, t1{};
    std::size_t first = 0, last = 0;
    Clock::time_point grew = Clock::now();
    std::uint64_t frame0 = 0;
    worst = 0;
    const auto end = Clock::now() + std::chrono::seconds(180);
    while (Clock::now() < end) {
      v.simulateMotion(true);
      const auto f0 = Clock::now();
      v.frame({}, 1.0 / 30);
      backend->present();
      const auto f1 = Clock::now();
      const std::size_t shown = v.session() ? v.session()->pointCount() : 0;
      if (shown > 0 && first == 0) {
        first = shown;
        t0 = f1;
        frame0 = v.frameNumber();
      } else if (first > 0) {
        worst = std::max(worst, std::chrono::duration<double, std::milli>(f1 - f0).count());
      }
      if (shown > last) {
        last = shown;
        grew = f1;
      }
      if (first > 0 && shown >= total) {
        t1 = f1;
        break;
      }
      // Clouds were dropped (counted): the whole team never arrives; stop once the server
      // has sent everything and nothing more came for 2 s.
      if (first > 0 && f1 - grew > std::chrono::seconds(2) && logSays(log, "published")) {
        t1 = grew;
        break;
      }
    }
    if (t1 == Clock::time_point{}) t1 = Clock::now();
    span = std::chrono::duration<double>(t1 - t0).count();
    ingest = double(v.session() ? v.session()->pointCount() - first : 0) / span;
    fps = double(v.frameNumber() - frame0) / span;
    dropped = double(tab.dropped);
    v.live().disconnect();
  }
  st.counters["points"] = double(total);
  st.counters["ingest_points_per_s"] = ingest;
  st.counters["fps"] = fps;
  st.counters["span_s"] = span;
  st.counters["worst_frame_ms"] = worst;
  st.counters["dropped"] = dropped;
}

BENCHMARK_CAPTURE(BM_FoxgloveIntoWindow, paced, 1.5e6)
    ->Name("ui/live/foxglove-loopback-1.5M-pts-s/motion-lod/osmesa/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_FoxgloveIntoWindow, unpaced, 0.0)
    ->Name("ui/live/foxglove-loopback-max-rate/motion-lod/osmesa/lap-stereo-large")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
#endif
