// ROS 1 throughput: importing a 2.3 M-point bag (the simulated lap-stereo-large team,
// exported once) and the live ingest path (decode + reorder + pose + Session::append)
// without the transport. The targets: bag import < 3 s, live ingest >= 1 M points/s.
#if GHOSTLAB_WITH_ROS
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>

#include "core/sim/TeamSimulator.h"
#include "io/FrameSource.h"
#include "io/ScenarioReader.h"
#include "io/ros/LiveIngest.h"
#include "io/ros/RosBagSource.h"
#include "io/ros/RosBagWriter.h"

namespace {
using namespace ghostlab;

const std::string& largeBag() {
  static const std::string path = [] {
    const auto p = std::filesystem::temp_directory_path() / "ghostlab-bench-lap-stereo-large.bag";
    const Session s = sim::simulate(io::loadScenario("lap-stereo-large"), 1, nullptr);
    io::writeRosBag(s, p.string());
    return p.string();
  }();
  return path;
}

void BM_RosBagImport(benchmark::State& state) {
  const std::string& path = largeBag();
  std::size_t points = 0;
  for (auto _ : state) {
    io::RosBagSource src(path);
    const Session s = io::readAll(src);
    points = s.pointCount();
    benchmark::DoNotOptimize(s.cloud().xyz.data());
  }
  state.counters["points"] = double(points);
  state.counters["points_per_s"] = benchmark::Counter(double(points) * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RosBagImport)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_RosLiveIngest(benchmark::State& state) {
  // A 100 k-point cloud, x y z rgb intensity (point_step 20), as a stereo robot sends it.
  const std::size_t n = 100000;
  std::vector<std::uint8_t> bytes(20 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const float v[3] = {1.0f + 1e-5f * float(i), 0.5f, 0.2f};
    std::memcpy(bytes.data() + 20 * i, v, 12);
  }
  io::CloudView view;
  view.width = std::uint32_t(n);
  view.pointStep = 20;
  view.rowStep = std::uint32_t(20 * n);
  view.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}, {"rgb", 12, 7, 1}, {"intensity", 16, 7, 1}};
  view.data = bytes.data();
  view.dataSize = bytes.size();
  std::size_t points = 0;
  for (auto _ : state) {
    io::LiveIngest in({0.0, 10.0, 2.0});
    const int r = in.addRobot("robot1");
    Session s;
    for (int k = 0; k < 20; ++k) {
      io::StampedPose p;
      p.stamp = 100.0 + 0.1 * k;
      in.onPose(r, io::LiveIngest::PoseKind::Odometry, p, 0.0);
      in.onCloud(r, p.stamp, "", view, 0.0);
      in.tick(0.0);
      FrameData f;
      PoseSource how;
      while (in.pop(f, how)) {
        if (s.robots.empty()) s.robots = in.robots();
        s.append(std::move(f), how);
      }
    }
    points = s.pointCount();
  }
  state.counters["points_per_s"] = benchmark::Counter(double(points) * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RosLiveIngest)->Unit(benchmark::kMillisecond);

}  // namespace
#endif  // GHOSTLAB_WITH_ROS
