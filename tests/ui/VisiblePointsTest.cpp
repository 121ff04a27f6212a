// everyPointVisible, which lets the Viewer keep no list when the view draws every point,
// says "every point" exactly when visiblePoints lists them all, on the GUI tests' team
// (840 points: robots red and blue, frames at t = 0..3, 40 ghosts).
#include <gtest/gtest.h>

#include "tests/ui/GuiTestSession.h"
#include "ui/state/AppState.h"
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

// Each further class of the class file (dynamic, sensor noise) has its own toggle: hiding
// one hides exactly its points, the others and the unknown points stay; the state's JSON
// keeps the toggles.
TEST(VisiblePoints, EachFurtherClassHasItsOwnToggle) {
  Session s = guitest::teamSession();
  const TimelineCut cut(s.frames());
  LabelLayer hand{std::vector<LabelCode>(s.pointCount(), label::kUnknown), {}};
  for (std::size_t i = 0; i < hand.size(); i += 10) hand.codes[i] = label::kOtherBase;          // dynamic: 84
  for (std::size_t i = 5; i < hand.size(); i += 20) hand.codes[i] = LabelCode(label::kOtherBase + 1);  // noise: 42
  s.setHandLabels(hand);
  AppState st;
  st.time = 3.0;
  st.labelsFromHand = true;
  EXPECT_TRUE(everyPointVisible(s, st, cut));
  st.labelsShown.showOther(1, false);
  EXPECT_FALSE(everyPointVisible(s, st, cut));
  EXPECT_EQ(visiblePoints(s, st, cut).size(), s.pointCount() - 42);
  st.labelsShown.showOther(0, false);
  const auto shown = visiblePoints(s, st, cut);
  EXPECT_EQ(shown.size(), s.pointCount() - 84 - 42);
  for (auto i : shown) ASSERT_FALSE(label::isOther(s.handLabels().codes[i]));
  st.labelsShown.showOther(1, true);
  EXPECT_EQ(visiblePoints(s, st, cut).size(), s.pointCount() - 84);
  const AppState back = appStateFromJson(toJson(st), "test");
  EXPECT_EQ(back.labelsShown.others, (std::vector<std::uint8_t>{0, 1}));
}

// countLabels counts by a histogram of the codes (in parallel): every class, and the
// ghosts of each robot, over a layer longer than one of its parallel ranges (65 536).
TEST(VisiblePoints, LabelCountsCountEveryClassAndEachRobotsGhosts) {
  std::vector<LabelCode> codes(200003, label::kUnknown);
  std::size_t statics = 0, ghosts0 = 0, ghosts2 = 0, ghostsFar = 0;
  for (std::size_t i = 0; i < codes.size(); ++i) {
    if (i % 3 == 0) codes[i] = label::kStatic, ++statics;
    else if (i % 7 == 1) codes[i] = label::ghostOf(0), ++ghosts0;
    else if (i % 11 == 2) codes[i] = label::ghostOf(2), ++ghosts2;
    else if (i % 13 == 5) codes[i] = label::ghostOf(9), ++ghostsFar;  // a robot the session does not list
  }
  const LabelCounts c = countLabels(codes, 3);
  EXPECT_EQ(c.staticPts, statics);
  EXPECT_EQ(c.ghosts, ghosts0 + ghosts2 + ghostsFar);
  EXPECT_EQ(c.unknown, codes.size() - statics - ghosts0 - ghosts2 - ghostsFar);
  ASSERT_EQ(c.ghostsOfRobot.size(), 3u);
  EXPECT_EQ(c.ghostsOfRobot[0], ghosts0);
  EXPECT_EQ(c.ghostsOfRobot[1], 0u);
  EXPECT_EQ(c.ghostsOfRobot[2], ghosts2);
  const LabelCounts none = countLabels({}, 2);
  EXPECT_EQ(none.unknown + none.staticPts + none.ghosts, 0u);
  EXPECT_EQ(none.ghostsOfRobot, (std::vector<std::size_t>{0, 0}));
}

// A live intake counts only its new points' labels (countNewLabels): grown in uneven
// chunks (one past a parallel range, one empty, one a single code) with a robot joining
// midway, whose ghosts came before it did, the counts equal a full recount after each.
TEST(VisiblePoints, LabelCountsOfNewPointsEqualAFullRecount) {
  std::vector<LabelCode> all(300001);
  for (std::size_t i = 0; i < all.size(); ++i) {
    const std::size_t k = (i * 2654435761u) % 17;
    all[i] = k < 6 ? label::kStatic : k < 9 ? label::ghostOf(int(k % 3)) : k == 9 ? LabelCode(label::kOtherBase + 1) : label::kUnknown;
  }
  const std::size_t ends[] = {1000, 70000, 70000, 70001, 250000, all.size()};
  std::vector<LabelCode> codes;
  LabelCounts c = countLabels(codes, 2);
  for (const std::size_t end : ends) {
    codes.assign(all.begin(), all.begin() + std::ptrdiff_t(end));
    const std::size_t robots = end >= 250000 ? 3 : 2;  // robot 2's ghosts were there from the start
    countNewLabels(c, codes, robots);
    const LabelCounts full = countLabels(codes, robots);
    EXPECT_EQ(c.counted, end);
    EXPECT_EQ(c.unknown, full.unknown) << end;
    EXPECT_EQ(c.staticPts, full.staticPts) << end;
    EXPECT_EQ(c.ghosts, full.ghosts) << end;
    EXPECT_EQ(c.ghostsOfRobot, full.ghostsOfRobot) << end;
    EXPECT_EQ(c.ofOther, full.ofOther) << end;
    EXPECT_EQ(c.unknown + c.staticPts + c.ghosts + c.ofOther[1], end);
  }
  EXPECT_GT(c.ghostsOfRobot[2], 0u);
  // A shorter layer than was counted (another session's) is counted afresh.
  codes.resize(500);
  countNewLabels(c, codes, 3);
  EXPECT_EQ(c.counted, 500u);
  EXPECT_EQ(c.unknown + c.staticPts + c.ghosts + c.ofOther[1], 500u);
  EXPECT_EQ(c.ghosts, countLabels(codes, 3).ghosts);
}

}  // namespace
}  // namespace ghostlab::ui
