// The floor of drawing a cloud on llvmpipe, next to the scene's own draw (issue 19 part 3).
// On one backend's context at 1280x800, through the same camera (the scene's first look):
//   floor_ms       a bare OpenGL draw of every point (ui::BarePointDraw: one xyz vertex
//                  buffer, 1-pixel points, one grey, the simplest shader, one draw call)
//   floor_rgba_ms  the same with a per-point RGBA buffer (what a cloud in colour needs)
//   vtk_ms         ui::Scene rendering every point in one pass (CloudBlocks' VTK
//                  mappers, the legend and the blit to the backend's framebuffer), at the
//                  window's point size (2 pixels); the row's time
//   vtk_1px_ms     the same at 1-pixel points
//   vtk_over_floor       vtk_1px_ms / floor_ms (like for like: 1-pixel points)
//   vtk_over_floor_rgba  vtk_1px_ms / floor_rgba_ms (both in colour)
//   vtk_2px_over_floor_rgba  vtk_ms / floor_rgba_ms
// Every frame ends with the backend's present() (glFinish: llvmpipe's rasterising counted).
// The buffers are uploaded before the clock (first frames), so these are frames at rest.
// Sizes: lap-stereo-large (about 2.3 M points) and the same team with 4x the rays across
// and down (x16, about 36.7 M points). Names start with "ui/": `bench --ui`.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <string>
#include <vector>

#include "app/bench/BenchData.h"
#include "ui/render/BarePointDraw.h"
#include "ui/render/RenderBackend.h"
#include "ui/scene/Scene.h"

namespace {
using namespace ghostlab;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// The median of `n` timed calls of f (each ending with present()).
template <class F>
double medianMs(int n, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) {
    const auto t0 = Clock::now();
    f();
    t.push_back(msSince(t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void BM_DrawFloor(benchmark::State& st, const char* backendName, int factor, int repeats) {
  const Session& session = bench::stereoLargeScaled(factor);
  auto backend = ui::makeBackend(backendName, 1280, 800);
  const int w = backend->width(), h = backend->height();
  ui::Scene scene(session);
  auto vtkFrame = [&] {
    scene.render(*backend);
    backend->present();
  };
  for (int i = 0; i < 2; ++i) vtkFrame();  // VTK's set-up, the blocks' uploads
  const Eigen::Matrix4f clip = scene.worldToClip(w, h).cast<float>();

  // The same colours the scene draws (by robot), for the coloured floor.
  std::vector<std::uint8_t> rgba;
  scene.editColours([&](std::vector<std::uint8_t>& c) { rgba = c; });
  backend->makeCurrent();
  ui::BarePointDraw bare(session.cloud().xyz.data(), rgba.data(), session.pointCount());
  std::vector<std::uint8_t>().swap(rgba);
  auto floorFrame = [&](bool coloured) {
    backend->makeCurrent();
    bare.draw(clip, backend->framebuffer(), w, h, coloured);
    backend->present();
  };
  floorFrame(false);  // the upload, the programs' first use
  floorFrame(true);

  double floor = 0, floorRgba = 0, vtk1 = 0, vtk2 = 0;
  for (auto _ : st) {
    floor = medianMs(repeats, [&] { floorFrame(false); });
    floorRgba = medianMs(repeats, [&] { floorFrame(true); });
    scene.setPointSize(1);
    vtkFrame();  // (a new point size: VTK's shader state)
    vtk1 = medianMs(repeats, vtkFrame);
    scene.setPointSize(2);
    vtkFrame();
    vtk2 = medianMs(repeats, vtkFrame);
    st.SetIterationTime(vtk2 / 1000);
  }
  st.counters["points"] = double(session.pointCount());
  st.counters["floor_ms"] = floor;
  st.counters["floor_rgba_ms"] = floorRgba;
  st.counters["vtk_ms"] = vtk2;
  st.counters["vtk_1px_ms"] = vtk1;
  st.counters["vtk_over_floor"] = vtk1 / floor;
  st.counters["vtk_over_floor_rgba"] = vtk1 / floorRgba;
  st.counters["vtk_2px_over_floor_rgba"] = vtk2 / floorRgba;
}

BENCHMARK_CAPTURE(BM_DrawFloor, osmesa_large, "osmesa", 1, 5)
    ->Name("ui/draw/floor-vs-vtk/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_DrawFloor, egl_large, "egl", 1, 5)
    ->Name("ui/draw/floor-vs-vtk/egl/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_DrawFloor, osmesa_x16, "osmesa", 4, 3)
    ->Name("ui/draw/floor-vs-vtk/osmesa/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_DrawFloor, egl_x16, "egl", 4, 3)
    ->Name("ui/draw/floor-vs-vtk/egl/lap-stereo-large-x16")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);

}  // namespace
