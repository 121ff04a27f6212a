// The render layer on lap-stereo-large (about 2.3 M points): recolouring in every colour
// mode into a reused buffer (issue 4's target: <= 50 ms), at 1 and 2 threads, and one full
// frame at 1280x800 on each offscreen backend (the data already on the "GPU": the redraw
// cost while nothing changes, and after a recolour). Names start with "ui/": `bench --ui`.
#include <benchmark/benchmark.h>

#include "app/bench/BenchData.h"
#include "ui/colour/ColourModes.h"
#include "ui/render/RenderBackend.h"
#include "ui/scene/Scene.h"

namespace {
using namespace ghostlab;

const Mask& everyOtherKept() {
  static const Mask m = [] {
    Mask k(bench::stereoLarge().pointCount());
    for (std::size_t i = 0; i < k.size(); ++i) k[i] = std::uint8_t(i % 2);
    return k;
  }();
  return m;
}

void BM_Recolour(benchmark::State& st, ui::ColourMode mode) {
  const Session& s = bench::stereoLarge();
  auto cap = bench::threads(int(st.range(0)));
  ui::ColourOptions o;
  o.keep = &everyOtherKept();
  ui::Colouring c;
  ui::colourInto(s, mode, o, c);  // sizes the buffer once, as the window's scene does
  for (auto _ : st) {
    ui::colourInto(s, mode, o, c);
    benchmark::DoNotOptimize(c.rgba.data());
  }
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(s.pointCount()));
}

#define GHOSTLAB_RECOLOUR(mode, name)                                                          \
  BENCHMARK_CAPTURE(BM_Recolour, name, mode)                                                   \
      ->Name("ui/recolour/" #name "/lap-stereo-large")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond) \
      ->UseRealTime()
GHOSTLAB_RECOLOUR(ui::ColourMode::Robot, robot);
GHOSTLAB_RECOLOUR(ui::ColourMode::Sensor, sensor);
GHOSTLAB_RECOLOUR(ui::ColourMode::Height, height);
GHOSTLAB_RECOLOUR(ui::ColourMode::Rgb, rgb);
GHOSTLAB_RECOLOUR(ui::ColourMode::TruthGhosts, truth);
GHOSTLAB_RECOLOUR(ui::ColourMode::HandLabels, labels);
GHOSTLAB_RECOLOUR(ui::ColourMode::FilterOutcome, outcome);

void BM_Frame(benchmark::State& st, const char* backendName, bool recolour) {
  const Session& s = bench::stereoLarge();
  auto backend = ui::makeBackend(backendName, 1280, 800);
  ui::Scene scene(s);
  scene.recolour(ui::ColourMode::TruthGhosts);
  scene.setView(ui::parseViewSpec("iso"));
  scene.render(*backend);  // first frame: shaders and buffers
  backend->present();
  bool truth = true;
  for (auto _ : st) {
    if (recolour) {
      truth = !truth;
      scene.recolour(truth ? ui::ColourMode::TruthGhosts : ui::ColourMode::Robot);
    }
    scene.render(*backend);
    backend->present();
  }
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(s.pointCount()));
}

BENCHMARK_CAPTURE(BM_Frame, osmesa, "osmesa", false)
    ->Name("ui/frame/1280x800/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_Frame, egl, "egl", false)
    ->Name("ui/frame/1280x800/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_Frame, osmesa_recolour, "osmesa", true)
    ->Name("ui/frame_after_recolour/1280x800/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK_CAPTURE(BM_Frame, egl_recolour, "egl", true)
    ->Name("ui/frame_after_recolour/1280x800/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

}  // namespace
