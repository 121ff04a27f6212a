#pragma once
// Filter parameter files (`ghostlab filter --params FILE`, `eval`, the GUI's saved runs):
//   { "filter": "frequency", "resolution": 0.1, "k": 0.5 }
//   { "filter": "pipeline", "name": "mine", "mode": "union|intersection|sequence",
//     "stages": [ { "filter": "body" }, { "filter": "occupancy", "resolution": 0.05 } ] }
//   { "filter": "vfa", "spotlights": "auto" | [ { "min": [x, y, z], "max": [x, y, z] } ],
//     "spotlight_construction": { "slices": 4, ... }, "colour_blocks": "auto" | [ { "min": [r, g, b],
//     "max": [r, g, b] } ], "colour_fit": { "k": 1, "min_half_width": 12 } }
// "filter" is required; every other key is optional and defaults to the registry's value
// (FilterRegistry), but an unknown key, a wrong type, an out-of-range value or a box or
// block without its "min"/"max" is an error: std::runtime_error "<file>: key 'stages[1].k' ...".
// The keys of each filter are the snake_case names of its parameter struct's fields.
// The GUI's parameter form describes the same keys and ranges (core/filters/FilterParameters;
// tests/io/FilterParametersTest fails when a key or a range here is not described there).
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "core/filters/Filter.h"

namespace ghostlab::io {

std::unique_ptr<Filter> readFilterParams(const std::filesystem::path& file);
/// `source` names the document in errors.
std::unique_ptr<Filter> parseFilterParams(const nlohmann::json& doc, const std::string& source);

/// A registry name ("fd"), a preset in assets/presets ("fd" -> presets/fd.json when no such
/// filter exists), or a path to a parameter file (anything ending in .json).
std::unique_ptr<Filter> filterFromSpec(const std::string& nameOrFile);

}  // namespace ghostlab::io
