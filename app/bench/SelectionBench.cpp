// Selection through the screen on a stereo-sized cloud (issue 6's speed targets): a
// rectangle and a lasso through all of about 2.3 M points (<= 10 ms), and visible-only
// ones with the software depth buffer (<= 30 ms); a brush dab, a label assignment with its
// undo, and a plain single-thread loop as the reference the issue quotes.
// Two clouds, each seen from a corner of the room by a 1280 x 800 perspective view:
//  - lap-stereo-large as the simulator makes it (seed 1, bench::stereoLarge()), points in
//    frame order;
//  - "shuffled": 2.3 M points spread uniformly over the walls, floor, ceiling and a few
//    boxes of the same 4 m x 4 m x 3.5 m room, in random order, the worst case for the
//    mask and depth-buffer lookups (no two consecutive points land near each other).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/labels/EditHistory.h"
#include "core/labels/LabelAssignment.h"
#include "core/select/Projector.h"
#include "core/select/ScreenIndex.h"
#include "core/select/SelectionGrowth.h"
#include "core/select/ScreenSelection.h"
#include "app/bench/BenchData.h"

namespace {
using namespace ghostlab;
using namespace ghostlab::select;

constexpr std::size_t kPoints = 2'300'000;

const std::vector<float>& shuffledCloud() {
  static const std::vector<float> xyz = [] {
    std::vector<float> v;
    v.reserve(3 * kPoints);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::normal_distribution<float> noise(0.0f, 0.005f);
    const float X = 4.0f, Y = 4.0f, Z = 3.5f;
    while (v.size() < 3 * kPoints) {
      const float a = u(rng), b = u(rng), n = noise(rng);
      float x, y, z;
      switch (int(u(rng) * 7.0f)) {
        case 0: x = a * X; y = b * Y; z = n; break;            // floor
        case 1: x = a * X; y = b * Y; z = Z + n; break;        // ceiling
        case 2: x = n; y = a * Y; z = b * Z; break;            // walls
        case 3: x = X + n; y = a * Y; z = b * Z; break;
        case 4: x = a * X; y = n; z = b * Z; break;
        case 5: x = a * X; y = Y + n; z = b * Z; break;
        default: {                                             // boxes (robots, tables)
          const int k = int(u(rng) * 4.0f);
          x = 0.8f + float(k) * 0.8f + 0.5f * a;
          y = 1.0f + float(k % 2) * 1.5f + 0.5f * b;
          z = 0.3f * u(rng);
        }
      }
      v.insert(v.end(), {x, y, z});
    }
    return v;
  }();
  return xyz;
}

const std::vector<float>& simulatedCloud() { return bench::stereoLarge().cloud().xyz; }

enum class Cloud { Simulated, Shuffled };
PointSet points(Cloud c) {
  const std::vector<float>& v = c == Cloud::Simulated ? simulatedCloud() : shuffledCloud();
  return PointSet{v.data(), v.size() / 3, nullptr};
}

const Camera& view() {
  static const Camera c = Camera::perspective({0.3f, 0.3f, 1.6f}, {3.0f, 3.0f, 1.0f}, {0, 0, 1}, 60.0f, {1280, 800});
  return c;
}

// A rectangle over most of the view, and a 64-vertex star lasso over about the same area.
ScreenMask rectangle() { return ScreenMask::rectangle({140, 100}, {1140, 700}, view().viewport()); }
ScreenPolygon star() {
  ScreenPolygon p;
  for (int k = 0; k < 64; ++k) {
    const float a = float(k) * 2.0f * float(M_PI) / 64.0f, r = (k % 2 ? 250.0f : 390.0f);
    p.emplace_back(640.0f + 1.4f * r * std::cos(a), 400.0f + r * std::sin(a));
  }
  return p;
}

void selectBench(benchmark::State& state, Cloud cloud, const ScreenMask& mask, DepthTest test) {
  const PointSet pts = points(cloud);
  std::size_t selected = 0;
  for (auto _ : state) {
    const Selection s = selectOnScreen(pts, view(), mask, test);
    selected = s.count();
    benchmark::DoNotOptimize(selected);
  }
  state.counters["points"] = double(pts.count);
  state.counters["selected"] = double(selected);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(pts.count));
}

void BM_RectangleThrough(benchmark::State& state, Cloud c) { selectBench(state, c, rectangle(), DepthTest::Through); }
void BM_LassoThrough(benchmark::State& state, Cloud c) {
  selectBench(state, c, ScreenMask::polygon(star(), view().viewport()), DepthTest::Through);
}
void BM_RectangleVisible(benchmark::State& state, Cloud c) { selectBench(state, c, rectangle(), DepthTest::VisibleOnly); }
void BM_LassoVisible(benchmark::State& state, Cloud c) {
  selectBench(state, c, ScreenMask::polygon(star(), view().viewport()), DepthTest::VisibleOnly);
}
// A dab projecting the whole cloud (what a dab would cost without the stroke's index).
void BM_BrushDab(benchmark::State& state, Cloud c) {
  selectBench(state, c, ScreenMask::disc({640, 400}, 30.0f, view().viewport()), DepthTest::Through);
}

// A brush stroke: the screen index built at the press, then each dab through it.
void BM_BrushStrokeStart(benchmark::State& state, Cloud c) {
  const PointSet pts = points(c);
  for (auto _ : state) benchmark::DoNotOptimize(ScreenIndex(pts, view()).indexedPoints());
}
// One dab selects then deselects (so every iteration changes the same points).
void BM_BrushDabIndexed(benchmark::State& state, Cloud c) {
  const PointSet pts = points(c);
  const ScreenIndex index(pts, view());
  Selection sel(pts.count);
  const ScreenMask disc = ScreenMask::disc({640, 400}, 30.0f, view().viewport());
  std::size_t marked = 0;
  for (auto _ : state) {
    marked = index.mark(disc, sel, true);
    index.mark(disc, sel, false);
  }
  state.counters["selected"] = double(marked);
}

// Grow a brush dab's points by three rings of 2 cm neighbours (the voxel hash is built
// over the whole cloud each time).
void BM_GrowThreeRings(benchmark::State& state, Cloud c) {
  const PointSet pts = points(c);
  const Selection seed = selectOnScreen(pts, view(), ScreenMask::disc({640, 400}, 30.0f, view().viewport()),
                                        DepthTest::Through);
  std::size_t added = 0;
  for (auto _ : state) {
    Selection s = seed;
    added = growSelection(pts, s, 0.02f, 3);
  }
  state.counters["seed"] = double(seed.count());
  state.counters["added"] = double(added);
}

// The reference the issue quotes: one thread, project every point, look it up in the mask.
void BM_PlainLoopReference(benchmark::State& state, Cloud c) {
  const ScreenMask mask = ScreenMask::polygon(star(), view().viewport());
  const Projector proj(view());
  const PointSet pts = points(c);
  const float* xyz = pts.xyz;
  std::vector<std::uint8_t> out(pts.count);
  for (auto _ : state) {
    for (std::size_t i = 0; i < pts.count; ++i) {
      float px, py;
      const bool front = proj.project(xyz + 3 * i, px, py);
      out[i] = front && px >= 0 && py >= 0 && mask.contains(int(px), int(py));
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(pts.count));
}

void BM_LassoRasterise(benchmark::State& state) {
  const ScreenPolygon p = star();
  for (auto _ : state) benchmark::DoNotOptimize(ScreenMask::polygon(p, view().viewport()).area());
}

// Labeling the rectangle's points and undoing it: the edit's cost, and its memory.
void BM_AssignAndUndo(benchmark::State& state, Cloud c) {
  const PointSet pts = points(c);
  const Selection sel = selectOnScreen(pts, view(), rectangle(), DepthTest::Through);
  LabelLayer layer{std::vector<LabelCode>(pts.count, label::kUnknown)};
  labels::EditHistory history;
  for (auto _ : state) {
    history.apply(layer, labels::assignLabel(layer, sel, label::ghostOf(1)));
    history.undo(layer);
  }
  state.counters["selected"] = double(sel.count());
  state.counters["edit_bytes"] = double(history.memoryBytes());
}

}  // namespace

// Names follow `ghostlab bench`'s pairing: "ui/<case>-<cloud>/ghostlab" beside
// "ui/<case>-<cloud>/peer:<what>" (the plain loop the issue quotes; a brush dab that
// re-projects the whole cloud). Times are wall-clock; CPU is the whole process's.
#define GHOSTLAB_SELECT_BENCH(fn, name, role)                                                   \
  BENCHMARK_CAPTURE(fn, lap_stereo_large, Cloud::Simulated)                                     \
      ->Name("ui/" name "-lap-stereo-large/" role)                                              \
      ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();                  \
  BENCHMARK_CAPTURE(fn, shuffled, Cloud::Shuffled)                                              \
      ->Name("ui/" name "-shuffled-2.3M/" role)                                                 \
      ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()

GHOSTLAB_SELECT_BENCH(BM_RectangleThrough, "select_rectangle_through", "ghostlab");
GHOSTLAB_SELECT_BENCH(BM_LassoThrough, "select_lasso_through", "ghostlab");
GHOSTLAB_SELECT_BENCH(BM_PlainLoopReference, "select_lasso_through", "peer:plain-single-thread-loop");
GHOSTLAB_SELECT_BENCH(BM_RectangleVisible, "select_rectangle_visible", "ghostlab");
GHOSTLAB_SELECT_BENCH(BM_LassoVisible, "select_lasso_visible", "ghostlab");
GHOSTLAB_SELECT_BENCH(BM_BrushDabIndexed, "select_brush_dab", "ghostlab");
GHOSTLAB_SELECT_BENCH(BM_BrushDab, "select_brush_dab", "peer:full-projection");
GHOSTLAB_SELECT_BENCH(BM_BrushStrokeStart, "select_brush_stroke_start", "ghostlab");
GHOSTLAB_SELECT_BENCH(BM_GrowThreeRings, "select_grow_3_rings_2cm", "ghostlab");
GHOSTLAB_SELECT_BENCH(BM_AssignAndUndo, "labels_assign_and_undo", "ghostlab");
BENCHMARK(BM_LassoRasterise)->Name("ui/select_lasso_rasterise_64_vertices/ghostlab")->Unit(benchmark::kMicrosecond);
