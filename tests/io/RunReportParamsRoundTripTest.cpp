// The parameter JSON round trip between the editors' state and the command line: what the
// GUI saves (io/FilterParamsWriter) is read back the way `ghostlab filter --params` and
// `ghostlab eval` read it (io/FilterParamsReader) and gives the identical mask.
#include <gtest/gtest.h>

#include "core/analysis/ParameterSweep.h"
#include "core/analysis/VfaEditor.h"
#include "core/filters/FrequencyFilter.h"
#include "core/sim/TeamSimulator.h"
#include "io/FilterParamsReader.h"
#include "io/FilterParamsWriter.h"
#include "TempDir.h"

using namespace ghostlab;
using Eigen::AlignedBox3f;
using Eigen::Vector3f;

namespace {
Session stereoTeam() {
  sim::ScenarioSpec spec;
  spec.robots = {sim::teamRobot(0, SensorKind::Stereo), sim::teamRobot(1, SensorKind::Stereo),
                 sim::teamRobot(2, SensorKind::Stereo)};
  for (auto& r : spec.robots) {
    r.sensor.stereo.columns = 64;
    r.sensor.stereo.rows = 48;
  }
  spec.frameRate = 2.0;
  spec.maxFramesPerRobot = 10;
  return sim::simulate(spec, 3);
}

Mask viaFile(const Filter& edited, const Session& s, const std::filesystem::path& file) {
  io::writeFilterParams(file, edited);
  return io::readFilterParams(file)->run(s);
}
}  // namespace

TEST(RunReportParamsRoundTrip, EditedVfaSavesAndReRunsWithTheIdenticalMask) {
  const Session s = stereoTeam();
  ASSERT_GT(s.pointCount(), 1000u);
  test::TempDir dir;
  VfaEditor ed;
  ed.takeAutomaticSpotlights(s);
  ed.takeAutomaticColourBlocks(s);
  ASSERT_GT(ed.spotlights.size(), 0u);
  ASSERT_GT(ed.colourBlocks.size(), 0u);
  // Edits as an analyst makes them: a face dragged, a box duplicated and moved, a bound typed,
  // a block fitted to a selection with k = 1.7 and another block's bound typed.
  ed.spotlights.moveHandle(0, BoxHandle::face(2, true), Vector3f(0, 0, 0.137f));
  const std::size_t c = ed.spotlights.duplicate(0);
  ed.spotlights.moveHandle(c, BoxHandle::centre(), Vector3f(0.31f, -0.07f, 0.5f));
  ed.spotlights.setBound(1, 0, false, 0.123456f);
  std::vector<std::uint32_t> sel;
  for (std::uint32_t i = 0; i < s.pointCount(); i += 97) sel.push_back(i);
  ed.colourBlocks.addFitted(s.cloud(), sel, 1.7f);
  ed.colourBlocks.setBound(0, 1, true, 201);
  const VfaFilter edited = ed.filter();
  const Mask direct = edited.run(s);
  const Mask reread = viaFile(edited, s, dir / "vfa.json");
  EXPECT_EQ(reread, direct);
  // The re-read parameters are the edited ones, bit for bit.
  const auto back = io::readFilterParams(dir / "vfa.json");
  const auto* vfa = dynamic_cast<const VfaFilter*>(back.get());
  ASSERT_NE(vfa, nullptr);
  EXPECT_FALSE(vfa->params.autoSpotlights);
  ASSERT_EQ(vfa->params.spotlights.size(), ed.spotlights.size());
  for (std::size_t i = 0; i < ed.spotlights.size(); ++i) {
    EXPECT_EQ(vfa->params.spotlights[i].min(), ed.spotlights.box(i).min()) << i;
    EXPECT_EQ(vfa->params.spotlights[i].max(), ed.spotlights.box(i).max()) << i;
  }
  EXPECT_EQ(vfa->params.colourBlocks, ed.colourBlocks.blocks());
  // And an editor rebuilt from the file saves the same JSON again.
  EXPECT_EQ(io::filterParamsToJson(VfaEditor::fromParams(vfa->params).filter()), io::filterParamsToJson(edited));
  // The edits matter: the mask differs from the automatic VFA's.
  EXPECT_NE(direct, VfaFilter{}.run(s));
}

TEST(RunReportParamsRoundTrip, AutomaticSetsWithEditedConstructionRoundTrip) {
  const Session s = stereoTeam();
  test::TempDir dir;
  VfaEditor ed;
  ed.construction.slices = 6;
  ed.construction.distantFraction = 0.15f;
  ed.construction.thickness = 0.3f;
  ed.colourFit.k = 1.3f;
  EXPECT_EQ(viaFile(ed.filter(), s, dir / "auto.json"), ed.filter().run(s));
}

TEST(RunReportParamsRoundTrip, SweptFrequencyParametersRoundTrip) {
  const Session s = stereoTeam();
  test::TempDir dir;
  FrequencyFilter f;
  parameterSetter(f, "k")(f, 0.8);
  parameterSetter(f, "resolution")(f, 0.07);
  EXPECT_EQ(viaFile(f, s, dir / "freq.json"), f.run(s));
}
