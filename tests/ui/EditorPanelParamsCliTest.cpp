// The editors' parameter JSON re-run by the command line: an edited VFA (boxes dragged and
// duplicated, a block added and typed) saved as the GUI saves it, run by
// `ghostlab filter SESSION --params FILE -o OUT`, gives the mask the editor's filter gives.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "FilterCliRun.h"
#include "core/analysis/VfaEditor.h"
#include "core/filters/FrequencyFilter.h"
#include "io/FilterParamsWriter.h"
#include "io/LabelFile.h"
#include "io/SessionSource.h"

using namespace ghostlab;
using Eigen::Vector3f;

namespace {

using ui::clitest::cliMask;
using Scratch = ui::clitest::Scratch;

}  // namespace

TEST(EditorPanelParamsCli, EditedVfaReRunsHeadlessWithTheIdenticalMask) {
  const std::string source = "sim:lap-laser:2";
  const Session s = io::loadSession(source);
  ASSERT_GT(s.pointCount(), 10000u);
  VfaEditor ed;
  ed.takeAutomaticSpotlights(s);
  ed.takeAutomaticColourBlocks(s);
  ASSERT_GT(ed.spotlights.size(), 1u);
  ed.spotlights.moveHandle(0, BoxHandle::face(0, false), Vector3f(0.173f, 0, 0));
  const std::size_t c = ed.spotlights.duplicate(1);
  ed.spotlights.moveHandle(c, BoxHandle::corner(true, true, false), Vector3f(-0.2f, 0.11f, 0.3f));
  ed.spotlights.setBound(c, 2, true, 1.234567f);
  // (Laser points carry one grey: a block fitted to them would remove them all. The fit's
  // round trip is tested on a stereo team in io_tests.)
  const std::size_t b = ed.colourBlocks.add(ColourBlock{{200, 0, 0}, {255, 90, 90}});
  ed.colourBlocks.setBound(b, 1, true, 77);
  const VfaFilter edited = ed.filter();
  Scratch tmp("editor-cli");
  io::writeFilterParams(tmp.dir / "vfa.json", edited);
  const Mask headless = cliMask(source, tmp.dir / "vfa.json", tmp.dir / "out");
  const Mask inGui = edited.run(s);
  ASSERT_EQ(headless.size(), inGui.size());
  EXPECT_EQ(headless, inGui);
  // Not a trivial mask: it keeps some points and removes some.
  std::size_t kept = 0;
  for (auto k : inGui) kept += k;
  EXPECT_GT(kept, 0u);
  EXPECT_LT(kept, inGui.size());
}

TEST(EditorPanelParamsCli, TunedFrequencyReRunsHeadlessWithTheIdenticalMask) {
  const std::string source = "sim:lap-laser:2";
  const Session s = io::loadSession(source);
  FrequencyFilter f;
  f.params.k = 0.37f;
  f.params.resolution = 0.083f;
  Scratch tmp("editor-cli");
  io::writeFilterParams(tmp.dir / "freq.json", f);
  EXPECT_EQ(cliMask(source, tmp.dir / "freq.json", tmp.dir / "out"), f.run(s));
}
