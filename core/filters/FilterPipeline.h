#pragma once
// Filters combined. Masks keep points, so the modes are stated in terms of what is REMOVED:
//   Union        - a point is removed when any stage removes it (keep = AND of the masks);
//   Intersection - removed only when every stage removes it (keep = OR);
//   Sequence     - each stage runs on the points the previous stages kept (map statistics
//                  such as the frequency filter's then see only the survivors).
// Every stage runs on the same session; a pipeline of one stage is that stage.
#include <memory>
#include <vector>

#include "core/filters/Filter.h"

namespace ghostlab {

enum class PipelineMode { Union, Intersection, Sequence };
const char* toString(PipelineMode m);
/// Parses "union", "intersection", "sequence"; false for anything else.
bool parsePipelineMode(const std::string& s, PipelineMode& out);

class FilterPipeline : public Filter {
 public:
  explicit FilterPipeline(std::string name = "pipeline", PipelineMode mode = PipelineMode::Union)
      : name_(std::move(name)), mode(mode) {}
 private:
  std::string name_;

 public:
  FilterPipeline(const FilterPipeline& o);
  FilterPipeline& operator=(const FilterPipeline& o);

  std::string name() const override { return name_; }
  void setName(std::string n) { name_ = std::move(n); }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<FilterPipeline>(*this); }
  Mask runOn(const Session& session, const Mask* active, Progress* progress) const override;
  std::string choices(const Session& session) const override;

  FilterPipeline& add(std::unique_ptr<Filter> stage) {
    stages.push_back(std::move(stage));
    return *this;
  }

  PipelineMode mode;
  std::vector<std::unique_ptr<Filter>> stages;
};

}  // namespace ghostlab
