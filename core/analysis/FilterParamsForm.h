#pragma once
// The Filters tab's parameter form as a model (no pixels): one filter per registry name
// (frequency ... body, fd) with the parameters being edited, the one picked, and its
// scalar parameters as a flat list of fields drawn from core/filters/FilterParameters; a
// pipeline's stages come after its combination mode, keyed as FilterParamsReader names
// them ("stages[1].half_angle_deg"). Values are kept valid for the reader, so what the form
// holds always saves as a `ghostlab filter --params` file that reads back identically.
// Each filter keeps its edits when another is picked; revision() grows with every change
// of a value (the viewer schedules a re-run when it moves).
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/filters/FilterParameters.h"

namespace ghostlab {

struct FormField {
  std::string key;       // the JSON path: "k", "mode", "stages[0].resolution"
  std::string section;   // the stage it belongs to ("stage 1: frequency"), "" at the top level
  const ParameterSpec* spec = nullptr;
  double value = 0;
  double defaultValue = 0;  // what "Reset to defaults" gives
};

class FilterParamsForm {
 public:
  /// Every registry filter but the stage-less "pipeline", at its defaults; "frequency" picked.
  FilterParamsForm();
  FilterParamsForm(const FilterParamsForm& o);
  FilterParamsForm& operator=(const FilterParamsForm& o);

  /// The names offered, in registry order, then pipelines adopted under other names.
  const std::vector<std::string>& names() const { return names_; }
  const std::string& selected() const { return selected_; }
  /// False (and nothing changes) for a name not offered.
  bool select(const std::string& name);

  /// The picked filter with the form's parameters.
  const Filter& filter() const { return *filters_.at(selected_); }
  /// The filter kept under `name` (null when not offered): the viewer mirrors the VFA
  /// editor's boxes into "vfa" through it. Edits through it do not move revision().
  Filter* filterNamed(const std::string& name);

  std::vector<FormField> fields() const;
  /// Sets the picked filter's parameter `key` to the valid value nearest to `value`; true
  /// when it changed. Throws std::invalid_argument for a key the filter does not have.
  bool set(const std::string& key, double value);
  /// Every field of the picked filter back to its default (VFA's boxes and blocks stay).
  bool resetToDefaults();
  /// A loaded parameter set becomes the filter of its name (a new entry for a pipeline
  /// with a name not offered yet) and is picked.
  void adopt(std::unique_ptr<Filter> filter);
  /// A preset (the recommended pipeline) offered under its name, its values also its
  /// defaults: "Reset to defaults" gives them back, and they do not show as changed. Not
  /// picked; revision() does not move.
  void offerPreset(std::unique_ptr<Filter> filter);

  std::uint64_t revision() const { return revision_; }

 private:
  std::map<std::string, std::unique_ptr<Filter>> filters_;
  std::map<std::string, std::unique_ptr<Filter>> presets_;  // offered presets' own values
  std::vector<std::string> names_;
  std::string selected_;
  std::uint64_t revision_ = 0;
};

}  // namespace ghostlab
