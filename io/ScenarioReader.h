#pragma once
// Named team scenarios (assets/scenarios/NAME.json) and scenario files.
#include <string>
#include <vector>

#include "core/sim/Scenario.h"

namespace ghostlab::io {

/// A name (no '/' and no ".json") resolves to assets/scenarios/NAME.json; anything else is
/// read as a path. Throws std::runtime_error: for an unknown name, listing the known ones;
/// for a malformed file, naming the file and the key.
sim::ScenarioSpec loadScenario(const std::string& nameOrPath);

/// Reads a scenario from JSON text; `source` names it in error messages.
sim::ScenarioSpec parseScenario(const std::string& json, const std::string& source);

/// Names of the scenarios in assets/scenarios/, sorted.
std::vector<std::string> scenarioNames();

}  // namespace ghostlab::io
