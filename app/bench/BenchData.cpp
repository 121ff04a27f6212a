#include "app/bench/BenchData.h"

#include "core/sim/TeamSimulator.h"
#include "io/ScenarioReader.h"

namespace ghostlab::bench {

const Session& stereoLarge() {
  static const Session s = sim::simulate(io::loadScenario("lap-stereo-large"), 1);
  return s;
}

}  // namespace ghostlab::bench
