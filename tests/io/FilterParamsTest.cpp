#include <gtest/gtest.h>

#include <fstream>

#include "core/filters/DirectionFilter.h"
#include "core/filters/FilterPipeline.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/VfaFilter.h"
#include "io/FilterParamsReader.h"
#include "io/FilterParamsWriter.h"

using namespace ghostlab;
using nlohmann::json;

namespace {
std::string errorOf(const std::string& text) {
  try {
    io::parseFilterParams(json::parse(text), "p.json");
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(FilterParams, ReadsValuesAndKeepsDefaultsForMissingOnes) {
  auto f = io::parseFilterParams(json::parse(R"({"filter": "frequency", "k": 2.5})"), "p.json");
  auto* freq = dynamic_cast<FrequencyFilter*>(f.get());
  ASSERT_NE(freq, nullptr);
  EXPECT_FLOAT_EQ(freq->params.k, 2.5f);
  EXPECT_FLOAT_EQ(freq->params.resolution, FrequencyParams{}.resolution);
}

TEST(FilterParams, ReadsPipelinesAndExplicitVfaSets) {
  auto f = io::parseFilterParams(json::parse(R"({"filter": "pipeline", "name": "mine", "mode": "sequence",
      "stages": [{"filter": "direction", "half_angle_deg": 5},
                 {"filter": "vfa", "spotlights": [{"min": [0, 0, 0], "max": [1, 2, 3]}],
                  "colour_blocks": [{"min": [1, 2, 3], "max": [4, 5, 6]}]}]})"), "p.json");
  auto* p = dynamic_cast<FilterPipeline*>(f.get());
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->name(), "mine");
  EXPECT_EQ(p->mode, PipelineMode::Sequence);
  ASSERT_EQ(p->stages.size(), 2u);
  EXPECT_FLOAT_EQ(dynamic_cast<DirectionFilter&>(*p->stages[0]).params.halfAngleDeg, 5.0f);
  const VfaParams& v = dynamic_cast<VfaFilter&>(*p->stages[1]).params;
  EXPECT_FALSE(v.autoSpotlights);
  ASSERT_EQ(v.spotlights.size(), 1u);
  EXPECT_EQ(v.spotlights[0].max(), Eigen::Vector3f(1, 2, 3));
  ASSERT_EQ(v.colourBlocks.size(), 1u);
  EXPECT_EQ(v.colourBlocks[0], (ColourBlock{{1, 2, 3}, {4, 5, 6}}));
}

TEST(FilterParams, WriteThenReadGivesTheSameParameters) {
  FilterPipeline p("round", PipelineMode::Intersection);
  VfaFilter vfa;
  vfa.params.autoSpotlights = false;
  vfa.params.spotlights = {Eigen::AlignedBox3f(Eigen::Vector3f(-0.1f, 0.2f, 0.3f), Eigen::Vector3f(1.1f, 2.2f, 3.3f))};
  vfa.params.colour.k = 1.7f;
  FrequencyFilter freq({0.07f, 0.3f});
  p.add(vfa.clone()).add(freq.clone());
  const json j = io::filterParamsToJson(p);
  const auto back = io::parseFilterParams(j, "round.json");
  EXPECT_EQ(io::filterParamsToJson(*back), j);
  const auto& b = dynamic_cast<FilterPipeline&>(*back);
  EXPECT_EQ(dynamic_cast<VfaFilter&>(*b.stages[0]).params.spotlights[0].min(), vfa.params.spotlights[0].min());
  EXPECT_EQ(dynamic_cast<FrequencyFilter&>(*b.stages[1]).params.resolution, 0.07f);
}

TEST(FilterParams, BadFilesNameTheKey) {
  EXPECT_NE(errorOf(R"({"k": 1})").find("key 'filter' is missing"), std::string::npos);
  const std::string unknown = errorOf(R"({"filter": "frequncy"})");
  EXPECT_NE(unknown.find("p.json: key 'filter'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("frequncy"), std::string::npos);
  const std::string range = errorOf(R"({"filter": "frequency", "resolution": -1})");
  EXPECT_NE(range.find("key 'resolution' is -1, outside (0, 100]"), std::string::npos) << range;
  // 2^64 - 1 is named as written (it was once read as int64 -1).
  const std::string huge = errorOf(R"({"filter": "visibility", "min_count": 18446744073709551615})");
  EXPECT_NE(huge.find("key 'min_count' is 18446744073709551615, outside 1..1073741824"), std::string::npos) << huge;
  const std::string type = errorOf(R"({"filter": "frequency", "k": "big"})");
  EXPECT_NE(type.find("key 'k' must be a number"), std::string::npos) << type;
  const std::string typo = errorOf(R"({"filter": "direction", "half_angle": 5})");
  EXPECT_NE(typo.find("key 'half_angle' is not a parameter of filter 'direction'"), std::string::npos) << typo;
  const std::string nested = errorOf(R"({"filter": "pipeline", "stages": [{"filter": "body"}, {"filter": "body", "k": -2}]})");
  EXPECT_NE(nested.find("key 'stages[1].k' is -2"), std::string::npos) << nested;
  const std::string box = errorOf(R"({"filter": "vfa", "spotlights": [{"min": [0, 0, 0]}]})");
  EXPECT_NE(box.find("key 'spotlights[0].max' is missing"), std::string::npos) << box;
  const std::string mode = errorOf(R"({"filter": "pipeline", "mode": "both", "stages": [{"filter": "body"}]})");
  EXPECT_NE(mode.find("key 'mode' is 'both'"), std::string::npos) << mode;
  const std::string empty = errorOf(R"({"filter": "pipeline"})");
  EXPECT_NE(empty.find("key 'stages' is missing or empty"), std::string::npos) << empty;
  const std::string angle = errorOf(R"({"filter": "direction", "half_angle_deg": 90})");
  EXPECT_NE(angle.find("half_angle_deg' is 90, outside (0, 90)"), std::string::npos) << angle;
}

TEST(FilterParams, PresetsInAssetsAllParse) {
  for (const char* name : {"paper-fd", "body-and-occupancy", "vfa-paper", "visibility-band"})
    EXPECT_NO_THROW(io::filterFromSpec(name)) << name;
  EXPECT_THROW(io::filterFromSpec("no-such-filter"), std::invalid_argument);
}

TEST(FilterParams, OccupancyCarvingSettingsReadAndWrite) {
  auto f = io::parseFilterParams(
      json::parse(R"({"filter": "occupancy", "min_frames": 3, "pose_sigmas": 1.5, "max_stop": 0.4})"), "p.json");
  auto* occ = dynamic_cast<OccupancyFilter*>(f.get());
  ASSERT_NE(occ, nullptr);
  EXPECT_EQ(occ->params.minFrames, 3);
  EXPECT_FLOAT_EQ(occ->params.poseSigmas, 1.5f);
  EXPECT_FLOAT_EQ(occ->params.maxStop, 0.4f);
  const json j = io::filterParamsToJson(*f);
  EXPECT_EQ(j["min_frames"], 3);
  EXPECT_EQ(io::filterParamsToJson(*io::parseFilterParams(j, "round.json")), j);
  try {
    io::parseFilterParams(json::parse(R"({"filter": "occupancy", "min_frames": 0})"), "p.json");
    FAIL() << "min_frames 0 accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("min_frames"), std::string::npos) << e.what();
  }
}
