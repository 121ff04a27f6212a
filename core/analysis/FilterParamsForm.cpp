#include "core/analysis/FilterParamsForm.h"

#include <algorithm>
#include <stdexcept>

#include "core/filters/FilterPipeline.h"
#include "core/filters/FilterRegistry.h"

namespace ghostlab {

namespace {

/// The filter with its registry defaults: a leaf is made afresh by name; a pipeline keeps its
/// name and stages and gets mode union and each stage's defaults (fd: makeFilter("fd")).
std::unique_ptr<Filter> defaultsFor(const Filter& f) {
  if (auto* p = dynamic_cast<const FilterPipeline*>(&f)) {
    auto d = std::make_unique<FilterPipeline>(p->name(), PipelineMode::Union);
    for (const auto& s : p->stages) d->add(defaultsFor(*s));
    return d;
  }
  return makeFilter(f.name());
}

void collect(const Filter& f, const Filter& defaults, const std::string& prefix, const std::string& section,
             std::vector<FormField>& out) {
  for (const auto& spec : parameterSpecs(f)) out.push_back({prefix + spec.key, section, &spec, spec.get(f), spec.get(defaults)});
  auto* p = dynamic_cast<const FilterPipeline*>(&f);
  auto* dp = dynamic_cast<const FilterPipeline*>(&defaults);
  if (!p || !dp) return;
  for (std::size_t i = 0; i < p->stages.size() && i < dp->stages.size(); ++i) {
    const std::string sec = (section.empty() ? "" : section + " > ") + "stage " + std::to_string(i + 1) + ": " +
                            p->stages[i]->name();
    collect(*p->stages[i], *dp->stages[i], prefix + "stages[" + std::to_string(i) + "].", sec, out);
  }
}

/// The filter and spec a key of `f` names ("stages[1].k" descends into stage 1).
std::pair<Filter*, const ParameterSpec*> locate(Filter& f, const std::string& key) {
  if (key.rfind("stages[", 0) == 0) {
    auto* p = dynamic_cast<FilterPipeline*>(&f);
    const std::size_t close = key.find("].");
    if (p && close != std::string::npos) {
      std::size_t i = 0;
      try {
        i = std::stoul(key.substr(7, close - 7));
      } catch (const std::exception&) {
        return {nullptr, nullptr};
      }
      if (i < p->stages.size()) return locate(*p->stages[i], key.substr(close + 2));
    }
    return {nullptr, nullptr};
  }
  for (const auto& spec : parameterSpecs(f))
    if (spec.key == key) return {&f, &spec};
  return {nullptr, nullptr};
}

}  // namespace

FilterParamsForm::FilterParamsForm() {
  for (const auto& n : filterNames()) {
    if (n == "pipeline") continue;  // no stages: offered once a pipeline is loaded
    filters_[n] = makeFilter(n);
    names_.push_back(n);
  }
  selected_ = names_.front();
}

FilterParamsForm::FilterParamsForm(const FilterParamsForm& o)
    : names_(o.names_), selected_(o.selected_), revision_(o.revision_) {
  for (const auto& [n, f] : o.filters_) filters_[n] = f->clone();
  for (const auto& [n, f] : o.presets_) presets_[n] = f->clone();
}

FilterParamsForm& FilterParamsForm::operator=(const FilterParamsForm& o) {
  if (this != &o) {
    FilterParamsForm copy(o);
    filters_ = std::move(copy.filters_);
    presets_ = std::move(copy.presets_);
    names_ = std::move(copy.names_);
    selected_ = std::move(copy.selected_);
    revision_ = copy.revision_;
  }
  return *this;
}

bool FilterParamsForm::select(const std::string& name) {
  if (!filters_.count(name)) return false;
  selected_ = name;
  return true;
}

Filter* FilterParamsForm::filterNamed(const std::string& name) {
  auto it = filters_.find(name);
  return it == filters_.end() ? nullptr : it->second.get();
}

std::vector<FormField> FilterParamsForm::fields() const {
  std::vector<FormField> out;
  const Filter& f = filter();
  const auto preset = presets_.find(selected_);
  collect(f, preset != presets_.end() ? *preset->second : *defaultsFor(f), "", "", out);
  return out;
}

bool FilterParamsForm::set(const std::string& key, double value) {
  auto [f, spec] = locate(*filters_.at(selected_), key);
  if (!f) throw std::invalid_argument("filter '" + selected_ + "' has no parameter '" + key + "'");
  const double before = spec->get(*f);
  spec->set(*f, spec->clamp(value));
  if (spec->get(*f) == before) return false;
  ++revision_;
  return true;
}

bool FilterParamsForm::resetToDefaults() {
  bool changed = false;
  const std::uint64_t r = revision_;
  for (const auto& field : fields()) changed |= set(field.key, field.defaultValue);
  if (changed) revision_ = r + 1;  // one change
  return changed;
}

void FilterParamsForm::offerPreset(std::unique_ptr<Filter> filter) {
  if (!filter) throw std::invalid_argument("filter form: no preset to offer");
  const std::string name = filter->name();
  if (!filters_.count(name)) names_.push_back(name);
  presets_[name] = filter->clone();
  filters_[name] = std::move(filter);
}

void FilterParamsForm::adopt(std::unique_ptr<Filter> filter) {
  if (!filter) throw std::invalid_argument("filter form: nothing to adopt");
  const std::string name = filter->name();
  if (!filters_.count(name)) names_.push_back(name);
  filters_[name] = std::move(filter);
  selected_ = name;
  ++revision_;
}

}  // namespace ghostlab
