// The whole window (panels + scene) on lap-stereo-large (about 2.3 M points) at 1280x800,
// offscreen: frames while the camera moves (the LOD subsample) against frames at rest (every
// point), and recolouring through the window's own path (the C key). Issue 4's targets:
// >= 10 frames/s in motion, recolour <= 50 ms. Names start with "ui/": `bench --ui`.
#include <benchmark/benchmark.h>

#include <memory>

#include "app/bench/BenchData.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

namespace {
using namespace ghostlab;

std::shared_ptr<Session> sharedLarge() {
  static auto s = std::make_shared<Session>(bench::stereoLarge());
  return s;
}

ui::ViewerOptions benchOptions() {
  ui::ViewerOptions o;
  o.recentFile = "-";
  return o;
}

void BM_WindowFrame(benchmark::State& st, const char* backendName, bool moving) {
  auto backend = ui::makeBackend(backendName, 1280, 800);
  ui::Viewer v(*backend, benchOptions());
  v.show(sharedLarge(), "sim:lap-stereo-large");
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

BENCHMARK_CAPTURE(BM_WindowFrame, osmesa_motion, "osmesa", true)
    ->Name("ui/window/motion-lod/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);
BENCHMARK_CAPTURE(BM_WindowFrame, osmesa_rest, "osmesa", false)
    ->Name("ui/window/rest-full/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK_CAPTURE(BM_WindowFrame, egl_motion, "egl", true)
    ->Name("ui/window/motion-lod/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(20);
BENCHMARK_CAPTURE(BM_WindowFrame, egl_rest, "egl", false)
    ->Name("ui/window/rest-full/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// Recolouring as the window does it (colour mode cycled with the C key), during motion so
// the frame itself stays cheap; the counter is the recolour alone.
void BM_WindowRecolour(benchmark::State& st) {
  auto backend = ui::makeBackend("osmesa", 1280, 800);
  ui::Viewer v(*backend, benchOptions());
  v.show(sharedLarge(), "sim:lap-stereo-large");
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
BENCHMARK(BM_WindowRecolour)->Name("ui/window/recolour-key/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)
    ->UseRealTime()->Iterations(14);

}  // namespace
