#include "io/SessionSource.h"

#include <stdexcept>

#include "core/sim/TeamSimulator.h"
#include "io/PathOpener.h"
#include "io/ScenarioReader.h"

namespace ghostlab::io {

Session loadSession(const std::string& arg, Progress* progress) {
  if (arg.rfind("sim:", 0) != 0) return openPath(arg, progress);
  const SimulationRequest req = parseSimPath(arg);
  const sim::ScenarioSpec& spec = req.spec;
  const std::uint64_t seed = req.seed;
  try {
    return sim::simulate(spec, seed, progress);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(arg + ": " + e.what());
  }
}

}  // namespace ghostlab::io
