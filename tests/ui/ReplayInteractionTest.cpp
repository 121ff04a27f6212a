// A recorded interaction replayed offscreen: keys, a button click in a panel and a drag in
// the view act as they did in the window, and the same recording gives the same image.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "GuiTestSession.h"
#include "core/filters/FilterRegistry.h"
#include "tests/ui/SnapshotCompare.h"
#include "ui/app/Viewer.h"
#include "ui/app/WindowLoop.h"
#include "ui/render/PngFile.h"
#include "ui/render/RenderBackend.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace replay_interaction_test {

using namespace ghostlab;
using namespace ghostlab::ui;

namespace {

using snapshot::differingPixels;
ViewerOptions testOptions() {
  ViewerOptions o = guitest::teamViewerOptions();
  o.synchronousJobs = false;  // as in the window
  return o;
}

// The Filters menu sits at x 144..192 of the menu bar (File, Edit, View, Filters); its first item (the registry's first
// filter) is the line under the bar.
InputRecording interaction() {
  InputRecording r;
  r.width = 1280;
  r.height = 800;
  r.source = "team";
  r.frames = 24;
  auto at = [&](std::uint64_t f, InputEvent e) {
    e.frame = f;
    r.events.push_back(e);
  };
  at(1, InputEvent::key(input::k8, input::kPress));  // top view
  at(2, InputEvent::key(input::k8, input::kRelease));
  at(3, InputEvent::key(input::kF7, input::kPress));  // hide the Data panel
  at(4, InputEvent::key(input::kF7, input::kRelease));
  at(5, InputEvent::move(168, 9));  // open the Filters menu (press and release in one frame)
  at(6, InputEvent::button(input::kLeft, input::kPress));
  at(6, InputEvent::button(input::kLeft, input::kRelease));
  at(8, InputEvent::move(184, 30));  // its first item runs that filter
  at(9, InputEvent::button(input::kLeft, input::kPress));
  at(9, InputEvent::button(input::kLeft, input::kRelease));
  at(10, InputEvent::move(500, 450));  // drag in the view: orbit
  at(11, InputEvent::button(input::kLeft, input::kPress));
  for (int i = 1; i <= 5; ++i) at(11 + std::uint64_t(i), InputEvent::move(500 + 12.0 * i, 450 - 4.0 * i));
  at(17, InputEvent::button(input::kLeft, input::kRelease));
  at(18, InputEvent::scroll(0, 2));  // zoom in
  return r;
}

}  // namespace

TEST(ReplayInteraction, EventsActAsInTheWindow) {
  const InputRecording rec = interaction();
  auto backend = makeBackend("osmesa", rec.width, rec.height);
  ViewerOptions o = testOptions();
  o.synchronousJobs = true;
  Viewer v(*backend, o);
  v.open(rec.source);
  for (std::uint64_t f = 0; f < rec.frames; ++f) v.frame(rec.eventsOf(f), rec.stepOf(f));
  EXPECT_EQ(v.state().view, "top");
  EXPECT_FALSE(v.state().panels.data);
  // The menu click ran the first filter: one metrics row, outcome colours.
  ASSERT_EQ(v.metrics().size(), 1u);
  EXPECT_EQ(v.metrics()[0].filter, filterNames().front());
  EXPECT_EQ(v.metrics()[0].eval.counts.points, 840u);
  EXPECT_EQ(v.metrics()[0].eval.counts.ghosts, 40u);
  EXPECT_EQ(v.state().colourMode, "outcome");
  EXPECT_EQ(v.log().errorCount(), 0u);
}

TEST(ReplayInteraction, SameRecordingSameImageAndTheDragShows) {
  const InputRecording rec = interaction();
  const RgbaImage a = replayOffscreen(testOptions(), rec, "osmesa");
  const RgbaImage b = replayOffscreen(testOptions(), rec, "osmesa");
  ASSERT_EQ(a.width, 1280);
  ASSERT_EQ(a.height, 800);
  EXPECT_EQ(differingPixels(a, b), 0u);
  // Without the drag and the zoom the view differs.
  InputRecording noDrag = rec;
  std::erase_if(noDrag.events, [](const InputEvent& e) { return e.frame >= 10; });
  const RgbaImage c = replayOffscreen(testOptions(), noDrag, "osmesa");
  EXPECT_GT(differingPixels(a, c), 1000u);
  if (const char* dir = std::getenv("GHOSTLAB_TEST_OUTPUT")) {
    writePng(std::filesystem::path(dir) / "replay-interaction.png", a);
    writePng(std::filesystem::path(dir) / "replay-no-drag.png", c);
  }
}

}  // namespace replay_interaction_test
