// everyPointVisible, which lets the Viewer keep no list when the view draws every point,
// says "every point" exactly when visiblePoints lists them all, on the GUI tests' team
// (840 points: robots red and blue, frames at t = 0..3, 40 ghosts).
#include <gtest/gtest.h>

#include "tests/ui/GuiTestSession.h"
#include "ui/state/VisiblePoints.h"

namespace ghostlab::ui {
namespace {

struct Case {
  const char* what;
  void (*change)(AppState&);
  bool every;
};

TEST(VisiblePoints, EveryPointIsSaidExactlyWhenAllAreListed) {
  const Session s = guitest::teamSession();
  const TimelineCut cut(s.frames());
  const Case cases[] = {
      {"defaults, at the end of the log", [](AppState&) {}, true},
      {"robot blue hidden", [](AppState& a) { a.robotShown = {1, 0}; }, false},
      {"both robots listed as shown", [](AppState& a) { a.robotShown = {1, 1}; }, true},
      {"down lasers hidden", [](AppState& a) { a.sensorShown[std::size_t(SensorKind::DownLaser)] = false; }, false},
      {"timeline at t = 1.5", [](AppState& a) { a.time = 1.5; }, false},
      {"ghosts hidden", [](AppState& a) { a.labelsShown.ghosts = false; }, false},
      {"hand labels (none yet: every point unknown)", [](AppState& a) { a.labelsFromHand = true; }, true},
      {"hand labels, unknown hidden", [](AppState& a) { a.labelsFromHand = true; a.labelsShown.unknown = false; }, false},
  };
  for (const Case& c : cases) {
    AppState st;
    st.time = 3.0;
    c.change(st);
    const std::size_t listed = visiblePoints(s, st, cut).size();
    EXPECT_EQ(everyPointVisible(s, st, cut), c.every) << c.what;
    EXPECT_EQ(listed == s.pointCount(), c.every) << c.what << ": " << listed << " listed";
  }
}

}  // namespace
}  // namespace ghostlab::ui
