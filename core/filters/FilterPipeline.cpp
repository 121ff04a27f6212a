#include "core/filters/FilterPipeline.h"

#include <stdexcept>

namespace ghostlab {

const char* toString(PipelineMode m) {
  switch (m) {
    case PipelineMode::Union: return "union";
    case PipelineMode::Intersection: return "intersection";
    case PipelineMode::Sequence: return "sequence";
  }
  return "union";
}

bool parsePipelineMode(const std::string& s, PipelineMode& out) {
  if (s == "union") out = PipelineMode::Union;
  else if (s == "intersection") out = PipelineMode::Intersection;
  else if (s == "sequence") out = PipelineMode::Sequence;
  else return false;
  return true;
}

FilterPipeline::FilterPipeline(const FilterPipeline& o) : name_(o.name_), mode(o.mode) {
  for (const auto& s : o.stages) stages.push_back(s->clone());
}

FilterPipeline& FilterPipeline::operator=(const FilterPipeline& o) {
  if (this != &o) {
    FilterPipeline copy(o);
    name_ = std::move(copy.name_);
    mode = copy.mode;
    stages = std::move(copy.stages);
  }
  return *this;
}

Mask FilterPipeline::runOn(const Session& session, const Mask* active, Progress* progress) const {
  if (stages.empty()) throw std::invalid_argument(name_ + ": a pipeline needs at least one stage");
  const std::size_t n = session.pointCount();
  Mask result;
  for (std::size_t s = 0; s < stages.size(); ++s) {
    const Mask* input = active;
    if (mode == PipelineMode::Sequence && s > 0) input = &result;
    Mask m = stages[s]->runOn(session, input, nullptr);
    if (s == 0 || mode == PipelineMode::Sequence) {
      result = std::move(m);
    } else if (mode == PipelineMode::Union) {
      for (std::size_t i = 0; i < n; ++i) result[i] &= m[i];
    } else {
      for (std::size_t i = 0; i < n; ++i) result[i] |= m[i];
    }
    reportProgress(progress, double(s + 1) / double(stages.size()));
  }
  if (active)
    for (std::size_t i = 0; i < n; ++i) result[i] &= (*active)[i];
  return result;
}

std::string FilterPipeline::choices(const Session& session) const {
  std::string out;
  for (const auto& st : stages) {
    const std::string c = st->choices(session);
    if (!c.empty()) out += (out.empty() ? "" : "; ") + st->name() + ": " + c;
  }
  return out;
}

}  // namespace ghostlab
