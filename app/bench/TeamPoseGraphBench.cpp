// The team pose graph's refinement (core/mapping/TeamRefinement.h) on mirror-team-hall
// seed 1: 4 robots x 20 stops = 80 scans, from the sequential cooperative placement
// (observer anchoring, computed once outside the timing). One iteration is the whole
// refinement: every round's occupancy-list rebuild, scan matches, loop closures and
// Ceres solve. Issue #23's target: <= 5 s on 2 cores.
#include <benchmark/benchmark.h>

#include "app/bench/BenchData.h"
#include "core/mapping/CooperativeLocalizer.h"
#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"

namespace {
using namespace ghostlab;

struct HallPlacement {
  Session session;
  LocalizationParams params;
  LocalizationReport sequential;
};

const HallPlacement& hall() {
  static const HallPlacement h = [] {
    HallPlacement out;
    out.session = sim::simulate(io::loadScenario("mirror-team-hall"), 1);
    out.params.refinement.enabled = false;
    out.sequential = localize(out.session, out.params);
    out.params.refinement.enabled = true;
    return out;
  }();
  return h;
}

void BM_TeamRefinementHall80(benchmark::State& st) {
  auto cap = bench::threads(int(st.range(0)));
  const HallPlacement& h = hall();
  std::vector<Pose2> initial;
  std::vector<bool> fixed;
  for (const ScanLocalization& sc : h.sequential.scans) {
    initial.push_back(sc.pose);
    fixed.push_back(sc.fix == PoseFix::Anchor);
  }
  RefinementResult r;
  for (auto _ : st) {
    r = refineTeam(h.session, initial, fixed, h.sequential.teamSightings, h.params.resolution, h.params.band,
                   h.params.angleStep, h.params.occupancy, h.params.refinement);
    benchmark::DoNotOptimize(r);
  }
  double err = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.poses.size(); ++i)
    if (!fixed[i] && h.sequential.scans[i].truth) {
      err += r.poses[i].distanceTo(*h.sequential.scans[i].truth);
      ++n;
    }
  st.counters["scans"] = double(initial.size());
  st.counters["rounds"] = r.rounds;
  st.counters["constraints"] = double(r.graph.constraints.size());
  st.counters["solve_s"] = r.solution.seconds;
  st.counters["mean_err_m"] = n ? err / double(n) : 0;
}
BENCHMARK(BM_TeamRefinementHall80)
    ->Name("localization/team-pose-graph/mirror-team-hall-80-scans")
    ->ArgName("threads")
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
