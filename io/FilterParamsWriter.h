#pragma once
// A filter's parameters as the JSON FilterParamsReader reads (every key written, so a saved
// file pins every value): read(write(f)) gives a filter with identical parameters.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/filters/Filter.h"

namespace ghostlab::io {

nlohmann::json filterParamsToJson(const Filter& filter);
/// Writes atomically; throws std::runtime_error naming the file on failure.
void writeFilterParams(const std::filesystem::path& file, const Filter& filter);

}  // namespace ghostlab::io
