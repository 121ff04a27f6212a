// The Filters tab's form model without pixels: fields from the parameter descriptions,
// values kept valid, edits kept per filter, reset, pipelines' stages, adopting a loaded set.
#include <gtest/gtest.h>

#include "core/analysis/FilterParamsForm.h"
#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FilterPipeline.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/PositionFilter.h"

using namespace ghostlab;

namespace {
const FormField& field(const std::vector<FormField>& fs, const std::string& key) {
  for (const auto& f : fs)
    if (f.key == key) return f;
  throw std::out_of_range("no field " + key);
}
}  // namespace

TEST(FilterParamsForm, OffersEveryFilterButTheEmptyPipelineAtItsDefaults) {
  FilterParamsForm form;
  const std::vector<std::string> want{"frequency", "visibility", "position", "direction", "fd", "vfa", "occupancy", "body"};
  EXPECT_EQ(form.names(), want);
  EXPECT_EQ(form.selected(), "frequency");
  const auto fs = form.fields();
  ASSERT_EQ(fs.size(), 2u);
  EXPECT_EQ(fs[0].key, "resolution");
  EXPECT_FLOAT_EQ(float(field(fs, "k").value), FrequencyParams{}.k);
  EXPECT_EQ(field(fs, "k").defaultValue, field(fs, "k").value);
  ASSERT_TRUE(form.select("occupancy"));
  EXPECT_EQ(form.fields().size(), 12u);  // with auto_calibrate, hits_per_robot, unknown_pose_*
  EXPECT_FALSE(form.select("pipeline"));
  EXPECT_EQ(form.selected(), "occupancy");
}

TEST(FilterParamsForm, SetKeepsValuesValidAndCountsChanges) {
  FilterParamsForm form;
  const auto r0 = form.revision();
  EXPECT_TRUE(form.set("k", 1.25));
  EXPECT_FLOAT_EQ(dynamic_cast<const FrequencyFilter&>(form.filter()).params.k, 1.25f);
  EXPECT_EQ(form.revision(), r0 + 1);
  EXPECT_FALSE(form.set("k", 1.25));  // no change, no revision
  EXPECT_EQ(form.revision(), r0 + 1);
  // The reader wants resolution > 0: the form keeps it one shown step above.
  form.set("resolution", -3);
  EXPECT_FLOAT_EQ(dynamic_cast<const FrequencyFilter&>(form.filter()).params.resolution, 0.001f);
  EXPECT_THROW(form.set("half_angle_deg", 5), std::invalid_argument);
  ASSERT_TRUE(form.select("direction"));
  form.set("half_angle_deg", 400);
  EXPECT_FLOAT_EQ(dynamic_cast<const DirectionFilter&>(form.filter()).params.halfAngleDeg, 89.9f);
  ASSERT_TRUE(form.select("visibility"));
  form.set("min_count", 2.6);  // integers round
  EXPECT_EQ(field(form.fields(), "min_count").value, 3.0);
}

TEST(FilterParamsForm, EditsStayWithTheirFilterAndResetRestoresTheDefaults) {
  FilterParamsForm form;
  form.set("k", 0.9);
  ASSERT_TRUE(form.select("body"));
  form.set("k", 1.5);
  form.set("margin", 0.2);
  ASSERT_TRUE(form.select("frequency"));
  EXPECT_FLOAT_EQ(dynamic_cast<const FrequencyFilter&>(form.filter()).params.k, 0.9f);
  ASSERT_TRUE(form.select("body"));
  const auto r = form.revision();
  EXPECT_TRUE(form.resetToDefaults());
  EXPECT_EQ(form.revision(), r + 1);  // one change
  const auto& b = dynamic_cast<const BodyFilter&>(form.filter()).params;
  EXPECT_FLOAT_EQ(b.k, BodyParams{}.k);
  EXPECT_FLOAT_EQ(b.margin, BodyParams{}.margin);
  EXPECT_FALSE(form.resetToDefaults());
  ASSERT_TRUE(form.select("frequency"));  // the other filter's edit is not reset
  EXPECT_FLOAT_EQ(dynamic_cast<const FrequencyFilter&>(form.filter()).params.k, 0.9f);
}

TEST(FilterParamsForm, FdShowsItsModeThenEachStageUnderTheReadersKeys) {
  FilterParamsForm form;
  ASSERT_TRUE(form.select("fd"));
  const auto fs = form.fields();
  ASSERT_EQ(fs.size(), 5u);
  EXPECT_EQ(fs[0].key, "mode");
  EXPECT_EQ(fs[0].spec->type, ParameterType::Choice);
  EXPECT_EQ(fs[1].key, "stages[0].resolution");
  EXPECT_EQ(fs[1].section, "stage 1: frequency");
  EXPECT_EQ(fs[4].key, "stages[1].beyond");
  EXPECT_EQ(fs[4].section, "stage 2: direction");
  form.set("mode", 2);
  form.set("stages[1].half_angle_deg", 15);
  const auto& p = dynamic_cast<const FilterPipeline&>(form.filter());
  EXPECT_EQ(p.mode, PipelineMode::Sequence);
  EXPECT_FLOAT_EQ(dynamic_cast<const DirectionFilter&>(*p.stages[1]).params.halfAngleDeg, 15.0f);
  EXPECT_THROW(form.set("stages[2].k", 1), std::invalid_argument);
  form.resetToDefaults();
  EXPECT_EQ(p.mode, PipelineMode::Union);
  EXPECT_FLOAT_EQ(dynamic_cast<const DirectionFilter&>(*p.stages[1]).params.halfAngleDeg, DirectionParams{}.halfAngleDeg);
}

TEST(FilterParamsForm, AdoptingALoadedPipelineOffersItUnderItsName) {
  FilterParamsForm form;
  auto p = std::make_unique<FilterPipeline>("body+position", PipelineMode::Intersection);
  p->add(std::make_unique<BodyFilter>(BodyParams{2.0f, 0.1f, 0.02f})).add(std::make_unique<PositionFilter>());
  const auto r = form.revision();
  form.adopt(std::move(p));
  EXPECT_EQ(form.revision(), r + 1);
  EXPECT_EQ(form.selected(), "body+position");
  EXPECT_EQ(form.names().back(), "body+position");
  const auto fs = form.fields();
  EXPECT_EQ(field(fs, "mode").value, 1.0);
  EXPECT_EQ(field(fs, "mode").defaultValue, 0.0);
  EXPECT_FLOAT_EQ(float(field(fs, "stages[0].k").value), 2.0f);
  EXPECT_FLOAT_EQ(float(field(fs, "stages[0].k").defaultValue), BodyParams{}.k);
  // A copy is independent.
  FilterParamsForm copy = form;
  copy.set("stages[0].k", 4);
  EXPECT_FLOAT_EQ(float(field(form.fields(), "stages[0].k").value), 2.0f);
}

TEST(FilterParamsForm, AnOfferedPresetIsItsOwnDefaultsAndResetGivesItBack) {
  FilterParamsForm form;
  auto p = std::make_unique<FilterPipeline>("recommended", PipelineMode::Union);
  auto inner = std::make_unique<FilterPipeline>("near", PipelineMode::Intersection);
  inner->add(std::make_unique<BodyFilter>(BodyParams{3.0f, 0.15f, 0.03f}));
  p->add(std::make_unique<BodyFilter>()).add(std::move(inner));
  const auto r = form.revision();
  form.offerPreset(std::move(p));
  EXPECT_EQ(form.revision(), r);  // offered, not an edit
  EXPECT_EQ(form.selected(), "frequency");  // not picked
  EXPECT_EQ(form.names().back(), "recommended");
  ASSERT_TRUE(form.select("recommended"));
  for (const auto& f : form.fields()) EXPECT_EQ(f.value, f.defaultValue) << f.key;  // nothing shows as changed
  EXPECT_EQ(field(form.fields(), "stages[1].mode").value, 1.0);  // intersection, the preset's
  form.set("stages[1].mode", 0);
  form.set("stages[1].stages[0].margin", 0.5);
  EXPECT_TRUE(form.resetToDefaults());
  EXPECT_EQ(field(form.fields(), "stages[1].mode").value, 1.0);
  EXPECT_FLOAT_EQ(float(field(form.fields(), "stages[1].stages[0].margin").value), 0.15f);
  // Copies keep the preset's defaults.
  FilterParamsForm copy = form;
  copy.set("stages[1].mode", 0);
  EXPECT_EQ(field(copy.fields(), "stages[1].mode").defaultValue, 1.0);
}
