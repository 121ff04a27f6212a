// Exhaustive scan alignment on a sub-ceiling cross-section (seed 2, Sec. III-B): the plain
// loop against the branch-and-bound search and the parallel full distribution, on the same
// pose grid. Problem: a 20 m x 20 m map at 0.1 m (the paper's size), a scan of the cells
// within 6 m of the robot (three returns a cell, jittered by up to 3 cm), a window of +-2 m and a full turn at
// 0.5 deg (41 x 41 x 720 = 1.2 M poses).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "core/mapping/CrossSection.h"
#include "core/mapping/FastPoseSearch.h"
#include "core/mapping/PoseSearch.h"

namespace {
using namespace ghostlab;

struct AlignmentProblem {
  CrossSectionGrid map;
  std::vector<Eigen::Vector2d> scan;
  SearchWindow window;
};

const AlignmentProblem& problem() {
  static const AlignmentProblem p = [] {
    constexpr double r = 0.1;
    std::vector<Eigen::Vector2i> cells;
    for (int i = 0; i < 200; ++i) {
      cells.emplace_back(i, 0);
      cells.emplace_back(i, 199);
      cells.emplace_back(0, i);
      cells.emplace_back(199, i);
    }
    for (int i = 0; i < 120; ++i) cells.emplace_back(80, i);        // an inner wall
    for (int i = 40; i < 200; ++i) cells.emplace_back(i, 130);      // a corridor wall
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> u(5, 190);
    for (int k = 0; k < 25; ++k) {  // pillars and ducts
      const int x = u(rng), y = u(rng);
      for (int dx = 0; dx < 3; ++dx)
        for (int dy = 0; dy < 3; ++dy) cells.emplace_back(x + dx, y + dy);
    }
    AlignmentProblem out;
    out.map = CrossSectionGrid::fromCells(cells, r);
    const Pose2 truth{11.23, 6.87, 0.61};
    std::uniform_real_distribution<double> jitter(-0.03, 0.03);
    const double c = std::cos(truth.theta), s = std::sin(truth.theta);
    for (const Eigen::Vector2d& w : cellCentres(cells, r))
      for (int n = 0; n < 3; ++n) {  // three returns a cell, as a dense scan gives
        const double dx = w.x() - truth.x + jitter(rng), dy = w.y() - truth.y + jitter(rng);
        if (dx * dx + dy * dy > 36.0) continue;
        out.scan.emplace_back(c * dx + s * dy, -s * dx + c * dy);
      }
    out.window = SearchWindow::around({12.0, 6.0, 0.3}, 2.0, M_PI, r);
    return out;
  }();
  return p;
}

void BM_AlignmentPlainLoop(benchmark::State& state) {
  const AlignmentProblem& p = problem();
  PoseScore best;
  for (auto _ : state) {
    best = searchPlain(p.map, p.scan, p.window).best;
    benchmark::DoNotOptimize(best);
  }
  const PoseScore fast = searchFast(p.map, p.scan, p.window).best;
  if (fast.k != best.k || fast.di != best.di || fast.dj != best.dj || fast.score != best.score)
    state.SkipWithError("fast search and plain loop disagree");
  state.counters["poses"] = double(p.window.poseCount());
  state.counters["scan_points"] = double(p.scan.size());
  state.counters["best_score"] = best.score;
}
BENCHMARK(BM_AlignmentPlainLoop)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_AlignmentBranchAndBound(benchmark::State& state) {
  const AlignmentProblem& p = problem();
  SearchResult r;
  for (auto _ : state) {
    r = searchFast(p.map, p.scan, p.window);
    benchmark::DoNotOptimize(r.best);
  }
  state.counters["poses"] = double(p.window.poseCount());
  state.counters["nodes"] = double(r.evaluated);
  state.counters["best_score"] = r.best.score;
}
BENCHMARK(BM_AlignmentBranchAndBound)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AlignmentFullDistribution(benchmark::State& state) {
  const AlignmentProblem& p = problem();
  for (auto _ : state) {
    SearchResult r = searchDistribution(p.map, p.scan, p.window);
    benchmark::DoNotOptimize(r.surface.data());
  }
  state.counters["poses"] = double(p.window.poseCount());
}
BENCHMARK(BM_AlignmentFullDistribution)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

}  // namespace
