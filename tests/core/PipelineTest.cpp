#include <gtest/gtest.h>

#include "core/filters/FilterPipeline.h"
#include "core/filters/FilterRegistry.h"
#include "core/filters/FrequencyFilter.h"
#include "FilterTestData.h"

using namespace ghostlab;

namespace {
// Removes the points whose index is in a fixed set; records how many points it saw active.
class RemoveIndices : public Filter {
 public:
  explicit RemoveIndices(std::vector<std::size_t> idx) : idx_(std::move(idx)) {}
  std::string name() const override { return "remove"; }
  std::unique_ptr<Filter> clone() const override { return std::make_unique<RemoveIndices>(*this); }
  Mask runOn(const Session& s, const Mask* active, Progress*) const override {
    Mask m = active ? *active : Mask(s.pointCount(), 1);
    for (std::size_t i : idx_) m[i] = 0;
    return m;
  }

 private:
  std::vector<std::size_t> idx_;
};

Session sixPoints() {
  return test::cloudOf({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}, {5, 0, 0}});
}
}  // namespace

TEST(FilterPipeline, UnionRemovesWhatAnyStageRemoves) {
  FilterPipeline p("p", PipelineMode::Union);
  p.add(std::make_unique<RemoveIndices>(std::vector<std::size_t>{0, 1})).add(std::make_unique<RemoveIndices>(std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(p.run(sixPoints()), (Mask{0, 0, 0, 1, 1, 1}));
}

TEST(FilterPipeline, IntersectionRemovesWhatEveryStageRemoves) {
  FilterPipeline p("p", PipelineMode::Intersection);
  p.add(std::make_unique<RemoveIndices>(std::vector<std::size_t>{0, 1})).add(std::make_unique<RemoveIndices>(std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(p.run(sixPoints()), (Mask{1, 0, 1, 1, 1, 1}));
}

TEST(FilterPipeline, SequenceRunsEachStageOnTheSurvivors) {
  // Voxels (1 m): three points at x in [0,1), one at [1,2), two at [2,3).
  const Session s = test::cloudOf({{0.1f, 0, 0}, {0.2f, 0, 0}, {0.3f, 0, 0}, {1.5f, 0, 0}, {2.5f, 0, 0}, {2.6f, 0, 0}});
  FrequencyFilter freq({1.0f, 0.5f});
  // Alone: counts 3, 1, 2: mean 2, sd 0.816, cut 1.59 -> the lone point goes.
  EXPECT_EQ(freq.run(s), (Mask{1, 1, 1, 0, 1, 1}));
  // After removing two of the first voxel's points, counts are 1, 1, 2: mean 1.33, sd 0.471,
  // cut 1.098 -> the survivor of voxel 0 and the lone point both go.
  FilterPipeline seq("p", PipelineMode::Sequence);
  seq.add(std::make_unique<RemoveIndices>(std::vector<std::size_t>{0, 1})).add(freq.clone());
  EXPECT_EQ(seq.run(s), (Mask{0, 0, 0, 0, 1, 1}));
  // As a union, frequency sees every point and only the lone one goes beyond the first stage.
  FilterPipeline uni("p", PipelineMode::Union);
  uni.add(std::make_unique<RemoveIndices>(std::vector<std::size_t>{0, 1})).add(freq.clone());
  EXPECT_EQ(uni.run(s), (Mask{0, 0, 1, 0, 1, 1}));
}

TEST(FilterPipeline, CopiesAreDeepAndEmptyPipelinesThrow) {
  FilterPipeline p("p", PipelineMode::Union);
  EXPECT_THROW(p.run(sixPoints()), std::invalid_argument);
  p.add(std::make_unique<RemoveIndices>(std::vector<std::size_t>{0}));
  const FilterPipeline q = p;
  p.stages.clear();
  EXPECT_EQ(q.run(sixPoints()), (Mask{0, 1, 1, 1, 1, 1}));
}

TEST(FilterRegistry, KnowsEveryFilterAndNamesTheUnknownOne) {
  for (const auto& n : filterNames()) EXPECT_EQ(makeFilter(n)->name(), n);
  try {
    makeFilter("frequncy");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("frequncy"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("frequency"), std::string::npos);
  }
}
