#pragma once
// Filters by name, with their default parameters (the paper's where it gives them).
//   frequency, visibility, position, direction, vfa   - seed 1's filters
//   fd                                                 - frequency + direction (union)
//   occupancy, body                                    - GhostLab's own
//   pipeline                                           - an empty pipeline (stages from JSON)
#include <memory>
#include <string>
#include <vector>

#include "core/filters/Filter.h"

namespace ghostlab {

/// Throws std::invalid_argument naming the unknown filter and listing the known ones.
std::unique_ptr<Filter> makeFilter(const std::string& name);
/// The names makeFilter accepts, in table order (pipeline last).
std::vector<std::string> filterNames();
/// The filters `eval --filters all` runs, in table order.
std::vector<std::string> evaluatedFilterNames();

}  // namespace ghostlab
