#include "app/bench/BenchData.h"

#include <algorithm>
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
  return *stereoLargeScaledShared(factor);
}

std::shared_ptr<Session> stereoLargeScaledShared(int factor) {
  static std::mutex lock;
  static std::map<int, std::shared_ptr<Session>> made;
  std::lock_guard<std::mutex> hold(lock);
  auto& s = made[std::max(factor, 1)];
  if (!s && factor <= 1) {
    s = std::make_shared<Session>(stereoLarge());
  } else if (!s) {
    auto spec = io::loadScenario("lap-stereo-large");
    for (auto& r : spec.robots) {
      r.sensor.stereo.columns *= factor;
      r.sensor.stereo.rows *= factor;
    }
    s = std::make_shared<Session>(sim::simulate(spec, 1));
  }
  return s;
}

}  // namespace ghostlab::bench
