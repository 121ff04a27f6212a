// The parameter descriptions the GUI's form is drawn from (core/filters/FilterParameters)
// against the parameter files: every scalar key the writer writes is described, each
// description's setter sets the field the reader's key sets, and each range is exactly the
// one the reader accepts (bounds in, just outside out).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "core/filters/FilterParameters.h"
#include "core/filters/FilterRegistry.h"
#include "io/FilterParamsReader.h"
#include "io/FilterParamsWriter.h"

using namespace ghostlab;
using nlohmann::json;

namespace {

/// The scalar keys of a written parameter file ("spotlight_construction.slices"), without
/// "filter", a pipeline's name and stages, and VFA's boxes and blocks.
std::set<std::string> scalarKeys(const json& j) {
  std::set<std::string> out;
  for (const auto& [k, v] : j.items()) {
    if (k == "filter" || k == "name" || k == "stages" || k == "spotlights" || k == "colour_blocks") continue;
    if (v.is_object())
      for (const auto& [k2, v2] : v.items()) out.insert(k + "." + k2);
    else
      out.insert(k);
  }
  return out;
}

/// A parameter file of filter `name` with `key` (possibly "a.b") set to v.
json fileWith(const std::string& name, const ParameterSpec& spec, double v) {
  json j = {{"filter", name}};
  if (name == "pipeline" || name == "fd") j = {{"filter", "pipeline"}, {"stages", json::array({{{"filter", "frequency"}}})}};
  json value = spec.type == ParameterType::Integer ? json(std::int64_t(v)) : json(v);
  if (spec.type == ParameterType::Choice) value = spec.choices.at(std::size_t(v));
  const auto dot = spec.key.find('.');
  if (dot == std::string::npos) j[spec.key] = value;
  else j[spec.key.substr(0, dot)][spec.key.substr(dot + 1)] = value;
  return j;
}

bool readerAccepts(const std::string& name, const ParameterSpec& spec, double v) {
  try {
    io::parseFilterParams(fileWith(name, spec, v), "test");
    return true;
  } catch (const std::runtime_error&) {
    return false;
  }
}

std::vector<std::string> kinds() { return {"frequency", "visibility", "position", "direction", "body", "occupancy", "vfa", "fd"}; }

}  // namespace

TEST(FilterParameters, EveryScalarKeyTheWriterWritesIsDescribed) {
  for (const auto& name : kinds()) {
    const auto f = makeFilter(name);
    std::set<std::string> described;
    for (const auto& s : parameterSpecs(*f)) EXPECT_TRUE(described.insert(s.key).second) << name << " " << s.key;
    EXPECT_EQ(described, scalarKeys(io::filterParamsToJson(*f))) << name;
  }
}

TEST(FilterParameters, EachSetterSetsTheFieldTheReadersKeySets) {
  for (const auto& name : kinds()) {
    const auto base = makeFilter(name);
    for (const auto& spec : parameterSpecs(*base)) {
      const double def = spec.get(*base);
      ASSERT_TRUE(spec.valid(def)) << name << " " << spec.key << " default " << def;
      // A valid value away from the default.
      double v = spec.clamp(def + (spec.type == ParameterType::Real ? 7 * spec.step : 1));
      if (v == def) v = spec.clamp(def - (spec.type == ParameterType::Real ? 7 * spec.step : 1));
      ASSERT_NE(v, def) << name << " " << spec.key;
      v = double(float(v));  // what a float field holds
      auto bySpec = base->clone();
      spec.set(*bySpec, v);
      EXPECT_EQ(spec.get(*bySpec), v) << name << " " << spec.key;
      if (name == "fd") continue;  // its file is a pipeline of one frequency stage here
      const auto byReader = io::parseFilterParams(fileWith(name, spec, v), "test");
      EXPECT_EQ(io::filterParamsToJson(*byReader), io::filterParamsToJson(*bySpec)) << name << " " << spec.key;
    }
  }
}

TEST(FilterParameters, RangesAreTheReadersOwn) {
  for (const auto& name : kinds()) {
    const auto f = makeFilter(name);
    for (const auto& spec : parameterSpecs(*f)) {
      SCOPED_TRACE(name + " " + spec.key + " " + spec.rangeText());
      if (spec.type == ParameterType::Choice) {
        for (std::size_t i = 0; i < spec.choices.size(); ++i) EXPECT_TRUE(readerAccepts(name, spec, double(i)));
        EXPECT_FALSE(spec.valid(double(spec.choices.size())));
        continue;
      }
      const double eps = spec.type == ParameterType::Integer ? 1.0 : 1e-3 * std::max(1.0, std::abs(spec.max));
      // The upper bound, and just above it.
      EXPECT_EQ(spec.valid(spec.max), readerAccepts(name, spec, spec.max));
      EXPECT_EQ(spec.valid(spec.max), !spec.maxOpen);
      EXPECT_FALSE(spec.valid(spec.max + eps));
      EXPECT_FALSE(readerAccepts(name, spec, spec.max + eps));
      EXPECT_TRUE(readerAccepts(name, spec, spec.clamp(spec.max + eps)));
      if (spec.unboundedBelow) {
        EXPECT_TRUE(spec.valid(-1e5));
        EXPECT_TRUE(readerAccepts(name, spec, -1e5));
        continue;
      }
      const double epsLo = spec.type == ParameterType::Integer ? 1.0 : 1e-3 * std::max(1.0, std::abs(spec.min));
      EXPECT_EQ(spec.valid(spec.min), readerAccepts(name, spec, spec.min));
      EXPECT_EQ(spec.valid(spec.min), !spec.minOpen);
      EXPECT_FALSE(spec.valid(spec.min - epsLo));
      EXPECT_FALSE(readerAccepts(name, spec, spec.min - epsLo));
      EXPECT_TRUE(readerAccepts(name, spec, spec.clamp(spec.min - epsLo)));  // the form's nearest value reads
    }
  }
}
