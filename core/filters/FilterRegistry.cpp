#include "core/filters/FilterRegistry.h"

#include <stdexcept>

#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FilterPipeline.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/PositionFilter.h"
#include "core/filters/VfaFilter.h"
#include "core/filters/VisibilityFilter.h"

namespace ghostlab {

std::vector<std::string> filterNames() {
  return {"frequency", "visibility", "position", "direction", "fd", "vfa", "occupancy", "body", "pipeline"};
}

std::vector<std::string> evaluatedFilterNames() {
  return {"frequency", "visibility", "position", "direction", "fd", "vfa", "occupancy", "body"};
}

std::unique_ptr<Filter> makeFilter(const std::string& name) {
  if (name == "frequency") return std::make_unique<FrequencyFilter>();
  if (name == "visibility") return std::make_unique<VisibilityFilter>();
  if (name == "position") return std::make_unique<PositionFilter>();
  if (name == "direction") return std::make_unique<DirectionFilter>();
  if (name == "vfa") return std::make_unique<VfaFilter>();
  if (name == "occupancy") return std::make_unique<OccupancyFilter>();
  if (name == "body") return std::make_unique<BodyFilter>();
  if (name == "fd") {
    auto p = std::make_unique<FilterPipeline>("fd", PipelineMode::Union);
    p->add(std::make_unique<FrequencyFilter>()).add(std::make_unique<DirectionFilter>());
    return p;
  }
  if (name == "pipeline") return std::make_unique<FilterPipeline>("pipeline", PipelineMode::Union);
  std::string known;
  for (const auto& n : filterNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown filter '" + name + "' (known: " + known + ")");
}

}  // namespace ghostlab
