#include "app/bench/BenchData.h"

#include <map>
#include <memory>
#include <mutex>

#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"

namespace ghostlab::bench {

const Session& stereoLarge() {
  static const Session s = sim::simulate(io::loadScenario("lap-stereo-large"), 1);
  return s;
}

const Session& stereoLargeScaled(int factor) {
  if (factor <= 1) return stereoLarge();
  static std::mutex lock;
  static std::map<int, std::unique_ptr<Session>> made;
  std::lock_guard<std::mutex> hold(lock);
  auto& s = made[factor];
  if (!s) {
    auto spec = io::loadScenario("lap-stereo-large");
    for (auto& r : spec.robots) {
      r.sensor.stereo.columns *= factor;
      r.sensor.stereo.rows *= factor;
    }
    s = std::make_unique<Session>(sim::simulate(spec, 1));
  }
  return *s;
}

}  // namespace ghostlab::bench
