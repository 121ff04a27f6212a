#pragma once
// One description of every filter's scalar parameters: the JSON key, a label, the unit, the
// valid range, a help text, and a getter and setter on a filter of that kind. The GUI's
// parameter form is drawn from these (one loop, not one form per filter); the keys and
// ranges are those io/FilterParamsReader checks (tests/io/FilterParametersTest holds the
// two together), and the defaults are a default-constructed filter's (FilterRegistry).
// Not described here: VFA's spotlight boxes and colour blocks (edited in their own tabs)
// and a pipeline's name and stages (a pipeline's one scalar is its combination mode; the
// form walks its stages).
#include <functional>
#include <string>
#include <vector>

#include "core/filters/Filter.h"

namespace ghostlab {

enum class ParameterType { Real, Integer, Choice };

struct ParameterSpec {
  std::string key;    // the JSON key ("k", "spotlight_construction.thickness", "mode")
  std::string label;  // what the form shows
  std::string unit;   // "m", "deg", "SD", "points", ... ("" = none)
  std::string help;   // the tooltip
  ParameterType type = ParameterType::Real;
  double min = 0, max = 0;                // the valid range (Integer: inclusive)
  bool minOpen = false, maxOpen = false;  // the bound itself is not valid
  bool unboundedBelow = false;            // no lower bound (min is then ignored)
  double step = 0.01;                     // a drag's change per pixel
  int decimals = 2;                       // digits shown; an open bound is kept one such step inside
  std::vector<std::string> choices;       // Choice: the values, as JSON strings; the value is an index
  std::function<double(const Filter&)> get;
  std::function<void(Filter&, double)> set;

  /// Whether FilterParamsReader accepts v for this key.
  bool valid(double v) const;
  /// The valid value nearest to v (Integer: rounded; Choice: an index in range).
  double clamp(double v) const;
  /// The range as the reader's errors write it, with the unit: "(0, 100] m", "(-inf, 0]".
  std::string rangeText() const;
};

/// The scalar parameters of a filter of `filter`'s kind (frequency, visibility, position,
/// direction, body, occupancy, vfa, a pipeline); empty for another kind.
const std::vector<ParameterSpec>& parameterSpecs(const Filter& filter);

}  // namespace ghostlab
