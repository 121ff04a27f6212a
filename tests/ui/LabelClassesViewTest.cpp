// A class file through the Viewer: its key gives the selection its class, the legend and the
// hand-label colours follow it, an export holds its ids, and the sidecar beside the export
// names the annotator and the labeling time the input took.
#include <gtest/gtest.h>

#include "LabelingTestSupport.h"
#include "io/LabelFile.h"
#include "io/LabelSidecar.h"
#include "ui/colour/ColourModes.h"
#include "ui/render/RenderBackend.h"
#include "ui/tools/LabelingTools.h"

using namespace ghostlab;
using namespace ghostlab::ui;
namespace fs = std::filesystem;

namespace {
const Eigen::AlignedBox3f kCorner(Eigen::Vector3f(-1, -1, -1), Eigen::Vector3f(1.5f, 1.5f, 3));

LabelClasses doorClasses() {
  return LabelClasses::from({
      {"unknown", ClassRole::Unknown, 0, Rgb8{90, 90, 96}, "backspace"},
      {"wall", ClassRole::Static, 1, Rgb8{150, 150, 150}, "0"},
      {"ghost", ClassRole::Ghost, 2, std::nullopt, "1"},
      {"door", ClassRole::Other, 300, Rgb8{255, 0, 255}, "d"},
  });
}
}  // namespace

TEST(LabelClassesView, AClassFileKeyLabelsExportsItsIdAndTheSidecarNamesWhoAndHowLong) {
  const fs::path dir = labeltest::freshDir("classes-view");
  ViewerOptions o = labeltest::options(dir);
  o.loader = [](const std::string& source, Progress& p) {
    Session s = io::loadSession(source, &p);
    s.setClasses(doorClasses());
    return s;
  };
  o.annotator = "tester";
  auto backend = makeBackend("osmesa", 640, 480);
  Viewer v(*backend, o);
  v.open("sim:lap-laser:1");
  ASSERT_NE(v.session(), nullptr);
  v.labeling()->selectInBox(kCorner, select::SelectMode::Replace, v.state());
  const std::size_t selected = v.labeling()->selection().count();
  ASSERT_GT(selected, 0u);
  // Ctrl+D at frame 3, released at frame 4: the labeling time is the step between them.
  labeltest::Script script;
  script.key(3, input::letter('d'), input::kCtrl);
  labeltest::play(v, script.recording());
  const auto& codes = v.session()->handLabels().codes;
  EXPECT_EQ(std::size_t(std::count(codes.begin(), codes.end(), label::kOtherBase)), selected);

  const Colouring c = colourBy(*v.session(), ColourMode::HandLabels);
  bool doorInLegend = false;
  for (const auto& e : c.legend.entries)
    if (e.label == "door") {
      doorInLegend = true;
      EXPECT_EQ(e.count, selected);
      EXPECT_EQ(e.colour, (Rgb8{255, 0, 255}));
    }
  EXPECT_TRUE(doorInLegend);

  ASSERT_TRUE(v.labeling()->exportLabels(dir / "doors.label"));
  const auto values = io::readLabelValues(dir / "doors.label");
  EXPECT_EQ(std::size_t(std::count(values.begin(), values.end(), 300u)), selected);
  const auto sc = io::readLabelSidecar(dir / "doors.label", doorClasses());
  ASSERT_TRUE(sc.has_value());
  EXPECT_EQ(sc->provenance.annotator, "tester");
  EXPECT_NEAR(sc->provenance.labelingSeconds, script.recording().stepOf(4), 1e-9);
  EXPECT_GT(sc->provenance.created, 1700000000);
}
