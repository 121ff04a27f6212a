#pragma once
// One filter evaluation as JSON: the object `ghostlab eval --json` prints per filter and the
// run history's reports carry, so both speak the same keys.
#include <nlohmann/json.hpp>

#include "core/metrics/FilterEvaluation.h"

namespace ghostlab::io {

/// Counts, percentages, SA/DA/AA/HA, plane before/after, seconds, points per second.
nlohmann::json evaluationJson(const FilterEvaluation& e);
nlohmann::json floorPlaneJson(const FloorPlaneStats& p);

}  // namespace ghostlab::io
