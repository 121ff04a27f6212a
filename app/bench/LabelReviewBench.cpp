// Team labeling on lap-stereo-large (about 2.3 M points; issue 21, part 6): the agreement
// of two label sets (<= 50 ms), the disputed points' clusters (<= 200 ms), and the review
// mode's step to the next cluster in the window (<= 1 frame: the frame of the key frames
// the cluster and paints it). The two labelers: the truth, and the truth with seeded
// mistakes (the ghosts between 0.25 and 0.45 m high missed, called static; 4.5 % of the
// static points, drawn with seed 21, called ghosts of robot 0: about 100 K scattered points,
// the clusters' worst case). Names start with "ui/": `bench --ui`.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <random>

#include "app/bench/BenchData.h"
#include "core/labels/DisputeClusters.h"
#include "core/labels/LabelAgreement.h"
#include "core/labels/LabelReview.h"
#include "io/LabelFile.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

namespace {
using namespace ghostlab;

const LabelLayer& labelerB() {
  static const LabelLayer b = [] {
    const Session& s = bench::stereoLarge();
    LabelLayer l = s.truth();
    std::mt19937 rng(21);
    std::uniform_real_distribution<double> u(0, 1);
    for (std::size_t i = 0; i < l.size(); ++i) {
      LabelCode& c = l.codes[i];
      const float z = s.cloud().point(i).z();
      if (label::isGhost(c) && z >= 0.25f && z < 0.45f) c = label::kStatic;
      else if (c == label::kStatic && u(rng) < 0.045) c = label::ghostOf(0);
    }
    return l;
  }();
  return b;
}

const std::vector<std::uint32_t>& disputed() {
  static const std::vector<std::uint32_t> d = labels::disputedPoints({&bench::stereoLarge().truth(), &labelerB()});
  return d;
}

void BM_Agreement(benchmark::State& st) {
  const LabelLayer& a = bench::stereoLarge().truth();
  const LabelLayer& b = labelerB();
  for (auto _ : st) benchmark::DoNotOptimize(labels::agreement(a, b).kappa);
  st.counters["points"] = double(a.size());
  st.counters["disputed"] = double(disputed().size());
}
BENCHMARK(BM_Agreement)->Name("ui/labels_agree_two_sets-lap-stereo-large/ghostlab")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DisputeClusters(benchmark::State& st) {
  const FusedCloud& cloud = bench::stereoLarge().cloud();
  std::size_t clusters = 0, largest = 0;
  for (auto _ : st) {
    const auto c = labels::clusterDisputes(cloud, disputed(), labels::LabelReview::kDefaultRadius);
    clusters = c.size();
    largest = c.empty() ? 0 : c.front().members.size();
  }
  st.counters["disputed"] = double(disputed().size());
  st.counters["clusters"] = double(clusters);
  st.counters["largest"] = double(largest);
}
BENCHMARK(BM_DisputeClusters)->Name("ui/labels_dispute_clusters-lap-stereo-large/ghostlab")->Unit(benchmark::kMillisecond)->UseRealTime();

// The window (osmesa, 1280x800, the progressive draw at rest) with a review of the two open:
// each iteration is the frame with the N key (timed); the key's release and the frames until
// the view is at full detail again are not. steps_in_the_key_frame is the share of keys whose
// frame showed the next cluster (1 = every step within its frame).
void BM_ReviewStep(benchmark::State& st) {
  using Clock = std::chrono::steady_clock;
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "ghostlab-bench-review";
  fs::create_directories(dir);
  io::writeLabelFile(dir / "a.label", bench::stereoLarge().truth());
  io::writeLabelFile(dir / "b.label", labelerB());
  auto backend = ui::makeBackend("osmesa", 1280, 800);
  ui::ViewerOptions o;
  o.recentFile = "-";
  ui::Viewer v(*backend, std::move(o));
  v.show(bench::stereoLargeScaledShared(1), "sim:lap-stereo-large");
  v.frame({}, 1.0 / 30);
  if (!v.labeling() || !v.labeling()->openReview(dir / "a.label", dir / "b.label", dir / "merged.label")) {
    st.SkipWithError("the review did not open");
    return;
  }
  auto settle = [&] {
    for (int i = 0; i < 200 && (i == 0 || v.coarse() || !v.converged()); ++i) {
      v.frame({}, 1.0 / 30);
      backend->present();
    }
  };
  settle();
  double worst = 0, stepped = 0, n = 0;
  for (auto _ : st) {
    const std::size_t before = v.labeling()->review()->current();
    const auto t0 = Clock::now();
    v.frame({ui::InputEvent::key(ui::input::letter('n'), ui::input::kPress)}, 1.0 / 30);
    backend->present();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    st.PauseTiming();
    worst = std::max(worst, ms);
    stepped += v.labeling()->review()->current() != before ? 1 : 0;
    n += 1;
    v.frame({ui::InputEvent::key(ui::input::letter('n'), ui::input::kRelease)}, 1.0 / 30);
    settle();
    st.ResumeTiming();
  }
  st.counters["worst_step_frame_ms"] = worst;
  st.counters["steps_in_the_key_frame"] = n ? stepped / n : 0;
  st.counters["clusters"] = double(v.labeling()->review()->clusters().size());
  st.counters["recolour_ms"] = v.lastRecolourMs();
  fs::remove_all(dir);
}
BENCHMARK(BM_ReviewStep)->Name("ui/window/review-step/osmesa/lap-stereo-large")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(8);

}  // namespace
