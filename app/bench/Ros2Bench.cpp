// ROS 2 log import: the simulated lap-stereo-large team (2.3 M points) exported once as a
// zstd-chunked MCAP (io/ros2/Ros2LogWriter) and read back through RecordedLogSource, beside
// the ROS 1 bag import of the same team (the target: ratio >= 1).
#include <benchmark/benchmark.h>

#include <filesystem>

#include "core/sim/TeamSimulator.h"
#include "io/FrameSource.h"
#include "io/ScenarioReader.h"
#include "io/ros/RecordedLogSource.h"
#include "io/ros2/Ros2Log.h"
#include "io/ros2/Ros2LogWriter.h"
#if GHOSTLAB_WITH_ROS
#include "io/ros/RosBagSource.h"
#include "io/ros/RosBagWriter.h"
#endif

namespace {
using namespace ghostlab;

const Session& largeTeam() {
  static const Session s = sim::simulate(io::loadScenario("lap-stereo-large"), 1, nullptr);
  return s;
}

const std::filesystem::path& largeMcap() {
  static const std::filesystem::path p = [] {
    const auto path = std::filesystem::temp_directory_path() / "ghostlab-bench-lap-stereo-large.mcap";
    io::writeMcapLog(largeTeam(), path);
    return path;
  }();
  return p;
}

template <class Open>
void importBench(benchmark::State& state, Open open) {
  // One import first, untimed, for each row alike: the first import of a process pays for
  // its heap's first pages (zeroed by the kernel as they are touched), and after the team's
  // simulation that cost fell on whichever row ran first, 50-150 ms of it (measured: our
  // first import 133-221 ms, the next two 43-62 ms; the bag import's all 55-60 ms).
  io::readAll(*open());
  std::size_t points = 0;
  for (auto _ : state) {
    auto src = open();
    const Session s = io::readAll(*src);
    points = s.pointCount();
    benchmark::DoNotOptimize(s.cloud().xyz.data());
  }
  state.counters["points"] = double(points);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(points));
}

void BM_McapImport(benchmark::State& state) {
  const auto& path = largeMcap();
  importBench(state, [&] { return std::make_unique<io::RecordedLogSource>(io::openRos2Log(path)); });
}
BENCHMARK(BM_McapImport)->Name("ros2-import/lap-stereo-large/ghostlab")->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();

#if GHOSTLAB_WITH_ROS
const std::string& largeBag() {
  static const std::string p = [] {
    const auto path = std::filesystem::temp_directory_path() / "ghostlab-bench-lap-stereo-large-ros2peer.bag";
    io::writeRosBag(largeTeam(), path.string());
    return path.string();
  }();
  return p;
}

void BM_Ros1BagImportPeer(benchmark::State& state) {
  const auto& path = largeBag();
  importBench(state, [&] { return std::make_unique<io::RosBagSource>(path); });
}
BENCHMARK(BM_Ros1BagImportPeer)->Name("ros2-import/lap-stereo-large/peer:ros1-bag-import")->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
#endif

}  // namespace
