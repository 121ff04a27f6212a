// The self-calibrating occupancy carving and the robot inference on a scenario-family team
// exported to the benchmark layout (no robot ids, no covariance: core/analysis/UnnamedLog),
// beside OctoMap's insertPointCloud on the same frames; and calibrated carving on
// lap-stereo-large beside the fixed one (FilterBench.cpp).
#include <benchmark/benchmark.h>


#include "app/bench/BenchData.h"
#include "app/bench/OctoMapPeer.h"
#include "core/analysis/UnnamedLog.h"
#include "core/filters/OccupancyCalibration.h"
#include "core/filters/OccupancyFilter.h"
#include "core/fusion/ScanTracks.h"
#include "core/sim/ScenarioFamily.h"
#include "core/sim/TeamSimulator.h"

namespace {
using namespace ghostlab;
using benchmark::State;

// Family seed 7 (a tuning seed): five depth cameras, about 2.2 M points.
const Session& familyUnnamed() {
  static const Session s = asUnnamedLog(sim::simulate(sim::drawFamily(7).spec, 7));
  return s;
}

OccupancyFilter calibrated() {
  OccupancyParams p;
  p.autoCalibrate = 1;
  return OccupancyFilter(p);
}

void runOn(State& st, const Session& s, const Filter& f) {
  auto cap = bench::threads(int(st.range(0)));
  for (auto _ : st) benchmark::DoNotOptimize(f.run(s).data());
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(s.pointCount()));
}

void BM_AutoStereoLarge(State& st) { runOn(st, bench::stereoLarge(), calibrated()); }
BENCHMARK(BM_AutoStereoLarge)->Name("filters/occupancy-auto/ghostlab")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AutoFamily(State& st) { runOn(st, familyUnnamed(), calibrated()); }
BENCHMARK(BM_AutoFamily)->Name("filters/occupancy-auto/family-7-benchmark-layout")->ArgName("threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CalibrationFamily(State& st) {
  const Session& s = familyUnnamed();
  for (auto _ : st) benchmark::DoNotOptimize(calibrateOccupancy(s, OccupancyParams{}).params.resolution);
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(s.pointCount()));
}
BENCHMARK(BM_CalibrationFamily)->Name("filters/occupancy-calibration/family-7-benchmark-layout")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_OctoMapFamily(State& st) {
  // OctoMap at its calibrated voxel on the first frames up to 150 K points (as FilterBench).
  const Session& s = familyUnnamed();
  const double voxel = calibrateOccupancy(s, OccupancyParams{}).params.resolution;
  std::size_t points = 0;
  for (auto _ : st) {
    std::size_t size = 0;
    points = bench::insertIntoOctoMap(s, voxel, 150000, size);
    benchmark::DoNotOptimize(size);
  }
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(points));
}
BENCHMARK(BM_OctoMapFamily)->Name("filters/occupancy/family-7-benchmark-layout/peer:octomap-insertPointCloud")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

void BM_ScanTracksFamily(State& st) {
  const Session& s = familyUnnamed();
  std::vector<Eigen::Isometry3d> poses;
  for (const Frame& f : s.frames()) poses.push_back(f.meta.sensorPose);
  for (auto _ : st) benchmark::DoNotOptimize(inferScanTracks(poses).robots);
  st.SetItemsProcessed(std::int64_t(st.iterations()) * std::int64_t(poses.size()));
}
BENCHMARK(BM_ScanTracksFamily)->Name("fusion/scan-tracks/family-7 (scans)")->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
