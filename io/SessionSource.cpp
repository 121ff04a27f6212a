#include "io/SessionSource.h"

#include <stdexcept>

#include "core/sim/TeamSimulator.h"
#include "io/PathOpener.h"
#include "io/ScenarioReader.h"

namespace ghostlab::io {

Session loadSession(const std::string& arg, Progress* progress) {
  if (arg.rfind("sim:", 0) != 0) return openPath(arg, progress);
  std::string rest = arg.substr(4);
  std::uint64_t seed = 1;
  if (const auto colon = rest.find(':'); colon != std::string::npos) {
    const std::string s = rest.substr(colon + 1);
    rest = rest.substr(0, colon);
    std::size_t used = 0;
    try {
      seed = std::stoull(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (s.empty() || used != s.size()) throw std::runtime_error(arg + ": seed '" + s + "' is not a whole number");
  }
  if (rest.empty()) throw std::runtime_error(arg + ": no scenario name after 'sim:'");
  const sim::ScenarioSpec spec = loadScenario(rest);
  try {
    return sim::simulate(spec, seed, progress);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(arg + ": " + e.what());
  }
}

}  // namespace ghostlab::io
