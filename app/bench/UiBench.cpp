// The whole window (panels + scene) on lap-stereo-large (about 2.3 M points; some rows also on the same team with more stereo rays: -x4 about 9.2 M, -x16 about 36.7 M) at 1280x800,
// offscreen: frames while the camera moves (the LOD subsample) against frames at rest (every
// point in one pass), the progressive draw at rest (the subsample, then budget-sized steps:
// its worst frame is what blocks the UI thread), recolouring through the window's own path
// (the C key), and the process's memory with the cloud shown. Issue 4's targets: >= 10
// frames/s in motion, no UI-thread block over 100 ms, recolour <= 50 ms, < 60 bytes per
// point resident. Names start with "ui/": `bench --ui`.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/bench/BenchData.h"
#include "app/bench/ProcessMemory.h"
#include "io/AssetPaths.h"
#include "io/SessionSource.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

namespace {
using namespace ghostlab;

ui::ViewerOptions benchOptions() {
  ui::ViewerOptions o;
  o.recentFile = "-";
  return o;
}

void BM_WindowFrame(benchmark::State& st, const char* backendName, bool moving, int factor) {
  auto backend = ui::makeBackend(backendName, 1280, 800);
  ui::ViewerOptions o = benchOptions();
  o.progressive = false;  // at rest: the whole cloud in one frame (what the progressive draw avoids)
  ui::Viewer v(*backend, std::move(o));
  v.show(bench::stereoLargeScaledShared(factor), "sim:lap-stereo-large");
  v.simulateMotion(moving);
  for (int i = 0; i < 3; ++i) {  // first frames: shaders, buffers, the LOD model settles
    v.frame({}, 1.0 / 30);
    backend->present();
  }
  for (auto _ : st) {
    v.frame({}, 1.0 / 30);
    backend->present();
  }
  st.counters["points_drawn"] = double(v.stats().drawnPoints);
  st.counters["lod"] = v.stats().coarse ? 1 : 0;
  st.counters["fps"] = benchmark::Counter(double(st.iterations()), benchmark::Counter::kIsRate);
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(v.stats().drawnPoints));
}

BENCHMARK_CAPTURE(BM_WindowFrame, osmesa_motion, "osmesa", true, 1)
    ->Name("ui/window/motion-lod/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);
BENCHMARK_CAPTURE(BM_WindowFrame, osmesa_rest, "osmesa", false, 1)
    ->Name("ui/window/rest-full/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_WindowFrame, egl_motion, "egl", true, 1)
    ->Name("ui/window/motion-lod/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);
BENCHMARK_CAPTURE(BM_WindowFrame, egl_rest, "egl", false, 1)
    ->Name("ui/window/rest-full/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
// The same team with 4x the stereo rays across and down: about 36.7 M points.
BENCHMARK_CAPTURE(BM_WindowFrame, osmesa_motion_x16, "osmesa", true, 4)
    ->Name("ui/window/motion-lod/osmesa/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);
BENCHMARK_CAPTURE(BM_WindowFrame, egl_motion_x16, "egl", true, 4)
    ->Name("ui/window/motion-lod/egl/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);

// The progressive draw at rest: each iteration moves the camera for a frame (the LOD
// subsample), then draws frames with no input until every point is in. The worst of those
// frames is the longest the UI thread is blocked; converge_ms is the time to full detail;
// step_median_ms and step_p90_ms spread the frames after the first (the steps).
void BM_WindowConverge(benchmark::State& st, const char* backendName, int factor) {
  using Clock = std::chrono::steady_clock;
  auto backend = ui::makeBackend(backendName, 1280, 800);
  ui::Viewer v(*backend, benchOptions());
  v.show(bench::stereoLargeScaledShared(factor), "sim:lap-stereo-large");
  auto timed = [&](bool moving) {
    v.simulateMotion(moving);
    const auto t0 = Clock::now();
    v.frame({}, 1.0 / 30);
    backend->present();  // offscreen: glFinish, llvmpipe's rasterising included
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  for (int i = 0; i < 3; ++i) timed(true);  // shaders, buffers, the cost model settles
  while (v.coarse() || !v.converged()) timed(false);
  double worst = 0, first = 0, converge = 0, composite = 0, moving = 0;
  std::size_t steps = 0, runs = 0;
  std::vector<double> stepMs;  // every frame of the progressions after their first
  for (auto _ : st) {
    moving += timed(true);
    double total = 0, w = 0;
    std::size_t n = 0;
    // The LOD switch keeps the subsample for a couple of still frames, then the
    // progression runs until every point is in.
    for (int guard = 0; guard < 5000 && (n == 0 || v.coarse() || !v.converged()); ++guard) {
      const double ms = timed(false);
      if (n == 0) first += ms;
      else stepMs.push_back(ms);
      total += ms;
      w = std::max(w, ms);
      ++n;
    }
    composite += timed(false);  // converged: the accumulated image composited, no points drawn
    worst = std::max(worst, w);
    converge += total;
    steps += n;
    ++runs;
  }
  const double r = double(std::max<std::size_t>(runs, 1));
  st.counters["worst_frame_ms"] = worst;
  st.counters["converge_ms"] = converge / r;
  st.counters["frames_to_full"] = double(steps) / r;
  st.counters["first_rest_ms"] = first / r;
  st.counters["composite_ms"] = composite / r;
  st.counters["moving_ms"] = moving / r;
  st.counters["lod_points"] = double(v.lodBudget());
  // The step frames' spread against the 50 ms step target (ViewerOptions::stepFrameMs).
  std::sort(stepMs.begin(), stepMs.end());
  auto at = [&](double q) { return stepMs.empty() ? 0.0 : stepMs[std::size_t(q * double(stepMs.size() - 1))]; };
  st.counters["step_median_ms"] = at(0.5);
  st.counters["step_p90_ms"] = at(0.9);
}
BENCHMARK_CAPTURE(BM_WindowConverge, osmesa, "osmesa", 1)
    ->Name("ui/window/rest-progressive/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_WindowConverge, egl, "egl", 1)
    ->Name("ui/window/rest-progressive/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_WindowConverge, osmesa_x16, "osmesa", 4)
    ->Name("ui/window/rest-progressive/osmesa/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_WindowConverge, egl_x16, "egl", 4)
    ->Name("ui/window/rest-progressive/egl/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// Showing a session that has just loaded, as the window's open job does: the window has
// drawn a few frames already (its shaders compiled and buffers made, as after start-up or
// an earlier session), then showLoaded() hands it the session: a job thread makes what
// showing it costs a point (colours, bounds, an empty selection), the frames go on, and
// the frame that polls the finished job shows it (show_ms); frames with no input follow
// until full detail (worst_after_ms, converge_ms, frames_to_full), the first of them drawing the
// first image. worst_frame_ms is the longest frame from showLoaded() to full detail:
// the longest the UI thread blocks on opening a session (issue 19: under 100 ms).
// prepare_ms is the job's time (the UI thread is free meanwhile).
// With `replacing`, the window shows a copy of the session first (only the window holds
// it) and goes to full detail; the timed show then replaces it, so that the frame that
// shows the new session is also the one that lets go of the old one (issue 19: the old
// session is freed on a thread, not in that frame). free_on_ui_thread_ms is what freeing
// such a copy costs the thread that frees it (timed apart, on the bench's thread): what
// that frame paid before.
void BM_WindowShow(benchmark::State& st, const char* backendName, int factor, bool replacing = false) {
  using Clock = std::chrono::steady_clock;
  auto ms = [](Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); };
  double show = 0, showWorst = 0, worst = 0, worstAll = 0, converge = 0, frames = 0, prepare = 0, freeHere = 0;
  bench::stereoLargeScaledShared(factor);  // simulated once, before the clock
  for (auto _ : st) {
    auto backend = ui::makeBackend(backendName, 1280, 800);
    ui::Viewer v(*backend, benchOptions());
    // Six frames, a fifth of a second of an idle window: the first sets VTK up, the next
    // sets its window up, the three after warm up (the cloud's shader, the progressive
    // draw's buffers, the context's shaders).
    for (int i = 0; i < 6; ++i) {
      v.frame({}, 1.0 / 30);
      backend->present();
    }
    if (replacing) {
      st.PauseTiming();
      v.showLoaded(std::make_shared<Session>(*bench::stereoLargeScaledShared(factor)), "sim:lap-stereo-large-copy");
      for (int guard = 0; guard < 100000 && (!v.session() || v.coarse() || !v.converged()); ++guard) {
        v.frame({}, 1.0 / 30);
        backend->present();
      }
      st.ResumeTiming();
    }
    const Session* const before = v.session();
    const auto t0 = Clock::now();
    v.showLoaded(bench::stereoLargeScaledShared(factor), "sim:lap-stereo-large");
    double shownMs = 0;
    for (int guard = 0; guard < 100000 && v.session() == before; ++guard) {  // until the job's result is shown
      const auto f0 = Clock::now();
      v.frame({}, 1.0 / 30);
      backend->present();
      shownMs = ms(f0);
      worstAll = std::max(worstAll, shownMs);
    }
    prepare += ms(t0) - shownMs;
    show += shownMs;
    showWorst = std::max(showWorst, shownMs);
    double w = 0;
    int n = 0;
    const auto t1 = Clock::now();
    for (; n < 5000 && (n == 0 || v.coarse() || !v.converged()); ++n) {  // (the first draws the first image)
      const auto f0 = Clock::now();
      v.frame({}, 1.0 / 30);
      backend->present();
      w = std::max(w, ms(f0));
    }
    converge += ms(t1);
    worst = std::max(worst, w);
    worstAll = std::max(worstAll, w);
    frames += n;
    if (replacing) {  // what the replacing frame paid when it freed the old session itself
      st.PauseTiming();
      auto copy = std::make_shared<Session>(*bench::stereoLargeScaledShared(factor));
      const auto f0 = Clock::now();
      copy.reset();
      freeHere = std::max(freeHere, ms(f0));
      st.ResumeTiming();
    }
  }
  const double r = double(std::max<benchmark::IterationCount>(st.iterations(), 1));
  st.counters["prepare_ms"] = prepare / r;
  st.counters["show_ms"] = show / r;
  st.counters["show_worst_ms"] = showWorst;  // the first iteration: on memory never touched before
  st.counters["worst_after_ms"] = worst;
  st.counters["worst_frame_ms"] = worstAll;
  st.counters["converge_ms"] = converge / r;
  st.counters["frames_to_full"] = frames / r;
  if (replacing) st.counters["free_on_ui_thread_ms"] = freeHere;  // (the longest; not in the window's frames now)
}
BENCHMARK_CAPTURE(BM_WindowShow, osmesa, "osmesa", 1)
    ->Name("ui/window/show/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_WindowShow, egl, "egl", 1)
    ->Name("ui/window/show/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_WindowShow, osmesa_x16, "osmesa", 4)
    ->Name("ui/window/show/osmesa/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_WindowShow, egl_x16, "egl", 4)
    ->Name("ui/window/show/egl/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_WindowShow, osmesa_replacing, "osmesa", 1, true)
    ->Name("ui/window/show-replacing/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_WindowShow, osmesa_x16_replacing, "osmesa", 4, true)
    ->Name("ui/window/show-replacing/osmesa/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// Resident memory with lap-stereo-large shown, loaded as the window loads it (simulated on
// a job thread), measured at each stage. The bytes-per-point figures are the whole
// process's, this benchmark program's: its base counts the peers' libraries too, which
// `ghostlab` does not load (the per-point row below measures the application itself). Run
// this row alone (`bench --ui --filter ui/memory`) or the rows before it (their shared
// copies of the session) are counted too. MB counters: base = before loading
// (libraries, of which base_file is file-backed, shared with other processes), load = the
// session and the scene's CPU side, arena_free = what malloc held free after loading,
// trimmed = what malloc_trim returned, draw = the first frames (VTK's buffers and
// llvmpipe's copies of them: software GL keeps its "GPU" memory in RAM), lod = one
// frame in motion after that.
void BM_WindowMemory(benchmark::State& st, const char* source) {
  using bench::processMemory;
  const double mb = 1e6;
  for (auto _ : st) {
    bench::trimMalloc();
    const bench::ProcessMemory base = processMemory();
    auto backend = ui::makeBackend("osmesa", 1280, 800);
    ui::ViewerOptions o = benchOptions();
    o.synchronousJobs = true;  // loaded on the job thread, waited for
    o.loader = [](const std::string& source, Progress& p) { return io::loadSession(source, &p); };
    ui::Viewer v(*backend, std::move(o));
    v.open(source);
    v.waitForJobs();
    v.frame({}, 1.0 / 30);  // applies the loaded session
    const bench::ProcessMemory loaded = processMemory();
    const double n = double(v.session() ? v.session()->pointCount() : 1);
    bench::trimMalloc();
    const bench::ProcessMemory trimmed = processMemory();
    for (int i = 0; i < 1000 && !v.converged(); ++i) {
      backend->present();
      v.frame({}, 1.0 / 30);
    }
    backend->present();
    const bench::ProcessMemory drawn = processMemory();
    v.simulateMotion(true);
    v.frame({}, 1.0 / 30);
    backend->present();
    v.simulateMotion(false);
    const bench::ProcessMemory moved = processMemory();
    st.counters["rss_B_per_pt"] = double(moved.rss) / n;
    st.counters["pss_B_per_pt"] = double(moved.pss) / n;
    st.counters["anon_B_per_pt"] = double(moved.anonymous) / n;
    st.counters["variable_B_per_pt"] = double(moved.rss - std::min(moved.rss, base.rss)) / n;
    st.counters["base_MB"] = double(base.rss) / mb;
    st.counters["base_file_MB"] = double(base.fileRss) / mb;
    st.counters["base_file_pss_MB"] = double(base.filePss) / mb;
    st.counters["load_MB"] = (double(loaded.rss) - double(base.rss)) / mb;
    st.counters["arena_free_MB"] = double(loaded.mallocFree) / mb;
    st.counters["trimmed_MB"] = (double(loaded.rss) - double(trimmed.rss)) / mb;
    st.counters["draw_MB"] = (double(drawn.rss) - double(trimmed.rss)) / mb;
    st.counters["lod_MB"] = (double(moved.rss) - double(drawn.rss)) / mb;
    st.counters["malloc_in_use_MB"] = double(moved.mallocInUse) / mb;
    st.counters["points"] = n;
    st.counters["rss_MB"] = double(moved.rss) / mb;
  }
}
// The same for lap-stereo (1.59 M points, the same two stereo robots in a smaller room): run
// each row alone and the two rss figures give the cost of a point apart from the fixed
// costs (libraries, GL context, framebuffers): (rss_large - rss_small) / (points_large -
// points_small).
BENCHMARK_CAPTURE(BM_WindowMemory, small, "sim:lap-stereo:1")->Name("ui/memory/window/osmesa/lap-stereo")
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_WindowMemory, large, "sim:lap-stereo-large:1")->Name("ui/memory/window/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(1);

/// What `command` (a shell command line) prints on stdout, and its exit status.
std::string outputOf(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    status = -1;
    return out;
  }
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  status = pclose(pipe);
  return out;
}

/// One memory row above run alone, in a process of its own (this program, as
/// `--ui --json --filter '^NAME/'`): its points and resident MB; false if it failed.
bool memoryRowAlone(const std::string& name, double& points, double& rssMb, std::string& error) {
  int status = 0;
  const std::string self = (io::programFolder() / "ghostlab-bench").string();
  const std::string out = outputOf("'" + self + "' --ui --json --filter '^" + name + "/' 2>/dev/null", status);
  try {
    const auto j = nlohmann::json::parse(out);
    const auto& c = j.at("benchmarks").at(0).at("counters");
    points = c.at("points").get<double>();
    rssMb = c.at("rss_MB").get<double>();
    return true;
  } catch (const std::exception& e) {
    error = name + ": no result from its own process (exit status " + std::to_string(status) + "): " + e.what();
    return false;
  }
}

/// The application's own resident size with `source` shown at full detail: `ghostlab
/// render SOURCE --ui` (the GUI's frame loop and panels, offscreen, 1280x800), run from
/// beside this program, prints it. This process's would count the peers' libraries.
bool applicationResident(const std::string& source, double& points, double& rssMb, std::string& error) {
  const auto png = std::filesystem::temp_directory_path() / ("ghostlab-bench-" + std::to_string(getpid()) + ".png");
  int status = 0;
  const std::string cmd = "'" + (io::programFolder() / "ghostlab").string() + "' render '" + source +
                          "' --ui --size 1280x800 -o '" + png.string() + "' 2>&1";
  const std::string out = outputOf(cmd, status);
  std::error_code ec;
  std::filesystem::remove(png, ec);
  const auto at = out.find("resident: ");
  unsigned long long n = 0;
  if (status != 0 || at == std::string::npos || std::sscanf(out.c_str() + at, "resident: %lf MB for %llu points", &rssMb, &n) != 2) {
    error = cmd + " (exit status " + std::to_string(status) + ") printed no resident size: " + out.substr(0, 300);
    return false;
  }
  points = double(n);
  return true;
}

// The cost of a point apart from the fixed costs (libraries, GL context, framebuffers):
// the two rows above, each in a process of its own, and the slope between them,
// (rss_large - rss_small) / (points_large - points_small). fixed_MB is what the line puts
// at zero points. app_B_per_pt is the whole application's resident size per point with
// lap-stereo-large shown (`ghostlab render --ui`). Issue 4's target is < 60 bytes a point
// resident.
void BM_WindowMemoryPerPoint(benchmark::State& st) {
  double nSmall = 0, rssSmall = 0, nLarge = 0, rssLarge = 0, nApp = 0, rssApp = 0;
  for (auto _ : st) {
    std::string error;
    if (!memoryRowAlone("ui/memory/window/osmesa/lap-stereo", nSmall, rssSmall, error) ||
        !memoryRowAlone("ui/memory/window/osmesa/lap-stereo-large", nLarge, rssLarge, error) ||
        !applicationResident("sim:lap-stereo-large:1", nApp, rssApp, error)) {
      st.SkipWithError(error.c_str());
      return;
    }
  }
  const double slope = (rssLarge - rssSmall) * 1e6 / (nLarge - nSmall);
  st.counters["B_per_pt"] = slope;
  st.counters["fixed_MB"] = rssLarge - slope * nLarge / 1e6;
  st.counters["rss_small_MB"] = rssSmall;
  st.counters["rss_large_MB"] = rssLarge;
  st.counters["app_rss_MB"] = rssApp;
  st.counters["app_B_per_pt"] = rssApp * 1e6 / nApp;
}
BENCHMARK(BM_WindowMemoryPerPoint)->Name("ui/memory/window/osmesa/per-point")->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(1);

// Recolouring as the window does it (colour mode cycled with the C key), during motion so
// the frame itself stays cheap; the counter is the recolour alone.
void BM_WindowRecolour(benchmark::State& st, int factor) {
  auto backend = ui::makeBackend("osmesa", 1280, 800);
  ui::Viewer v(*backend, benchOptions());
  v.show(bench::stereoLargeScaledShared(factor), "sim:lap-stereo-large");
  v.simulateMotion(true);
  v.frame({}, 1.0 / 30);
  double sum = 0, worst = 0;
  std::size_t n = 0;
  for (auto _ : st) {
    v.frame({ui::InputEvent::key('C', ui::input::kPress), ui::InputEvent::key('C', ui::input::kRelease)}, 1.0 / 30);
    backend->present();
    sum += v.lastRecolourMs();
    worst = std::max(worst, v.lastRecolourMs());
    ++n;
  }
  st.counters["recolour_ms"] = n ? sum / double(n) : 0;
  st.counters["recolour_worst_ms"] = worst;
}
// Recolouring at rest (the C key with every point drawn): the key's frame recolours and
// restarts the progressive draw, whose steps upload the blocks' new colours as they draw
// them. worst_frame_ms is the longest frame from the key to full detail again, over the
// iterations (each a key press); recolour_worst_ms the dearest recolour alone. Issue 19:
// no frame over 100 ms, recolour <= 50 ms at 9.2 M points.
void BM_WindowRecolourAtRest(benchmark::State& st, const char* backendName, int factor) {
  using Clock = std::chrono::steady_clock;
  auto backend = ui::makeBackend(backendName, 1280, 800);
  ui::Viewer v(*backend, benchOptions());
  v.show(bench::stereoLargeScaledShared(factor), "sim:lap-stereo-large");
  auto timed = [&](std::vector<ui::InputEvent> events) {
    const auto t0 = Clock::now();
    v.frame(events, 1.0 / 30);
    backend->present();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  };
  for (int guard = 0; guard < 5000 && (guard < 3 || v.coarse() || !v.converged()); ++guard) timed({});
  double worst = 0, keyFrames = 0, recolourWorst = 0, recolour = 0, frames = 0;
  std::size_t n = 0;
  for (auto _ : st) {
    const double key = timed({ui::InputEvent::key('C', ui::input::kPress), ui::InputEvent::key('C', ui::input::kRelease)});
    keyFrames += key;
    recolour += v.lastRecolourMs();
    recolourWorst = std::max(recolourWorst, v.lastRecolourMs());
    worst = std::max(worst, key);
    int k = 0;
    for (; k < 5000 && (v.coarse() || !v.converged()); ++k) worst = std::max(worst, timed({}));
    frames += k;
    ++n;
  }
  const double r = double(std::max<std::size_t>(n, 1));
  st.counters["worst_frame_ms"] = worst;
  st.counters["key_frame_ms"] = keyFrames / r;
  st.counters["recolour_ms"] = recolour / r;
  st.counters["recolour_worst_ms"] = recolourWorst;
  st.counters["frames_to_full"] = frames / r;
}
BENCHMARK_CAPTURE(BM_WindowRecolourAtRest, osmesa_x4, "osmesa", 2)
    ->Name("ui/window/recolour-key-at-rest/osmesa/lap-stereo-large-x4")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(8);
BENCHMARK_CAPTURE(BM_WindowRecolourAtRest, egl_x4, "egl", 2)
    ->Name("ui/window/recolour-key-at-rest/egl/lap-stereo-large-x4")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(8);

BENCHMARK_CAPTURE(BM_WindowRecolour, large, 1)->Name("ui/window/recolour-key/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(14);
// At 4x the points (the same team, 2x the stereo rays across and down: about 9.2 M points):
// issue 19's target is <= 50 ms.
BENCHMARK_CAPTURE(BM_WindowRecolour, x4, 2)->Name("ui/window/recolour-key/osmesa/lap-stereo-large-x4")->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(14);

}  // namespace
