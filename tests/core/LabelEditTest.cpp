// View filters (hide labeled, one class, isolate a robot or frame), pre-labeling proposals
// and the confusion counts between hand labels and truth, on a hand-built session.
#include <gtest/gtest.h>

#include "core/labels/LabelAssignment.h"
#include "core/labels/LabelConfusion.h"
#include "core/labels/LabelProposal.h"
#include "core/labels/ViewFilter.h"
#include "core/model/Session.h"

using namespace ghostlab;
using namespace ghostlab::labels;

namespace {

// Three robots posed at (1,1), (3,1) and (1,3), one frame each at t = 0, in that order,
// with 4 points each (indices 0..3, 4..7, 8..11); sensor frame = world frame.
Session threeRobots() {
  Session s;
  for (int r = 0; r < 3; ++r) {
    Robot rb;
    rb.id = r;
    rb.name = "r";
    rb.name += std::to_string(r);  // (GCC 12 warns falsely on "r" + string)
    s.robots.push_back(rb);
  }
  const double xs[3] = {1, 3, 1}, ys[3] = {1, 1, 3};
  for (int r = 0; r < 3; ++r) {
    FrameData f;
    f.meta.robot = r;
    f.meta.stamp = 0;
    f.meta.estimate = Pose2{xs[r], ys[r], 0};
    f.meta.sensorPose = Eigen::Isometry3d::Identity();
    for (int k = 0; k < 4; ++k) {
      // Robot 0 sees a point near robot 1 (3.1, 1) and one near robot 2 (1, 2.9).
      float x = 2.0f + 0.1f * float(k), y = 2.0f;
      if (r == 0 && k == 0) x = 3.1f, y = 1.0f;
      if (r == 0 && k == 1) x = 1.0f, y = 2.9f;
      f.points.xyz.insert(f.points.xyz.end(), {x, y, 0.5f});
    }
    s.append(std::move(f), PoseSource::AsGiven);
  }
  return s;
}

LabelLayer codes(std::initializer_list<int> c) {
  LabelLayer l;
  for (int v : c) l.codes.push_back(LabelCode(v));
  return l;
}

std::size_t shownCount(const Mask& m) { return std::size_t(std::count(m.begin(), m.end(), 1)); }

}  // namespace

TEST(LabelViewFilter, HideShowIsolate) {
  const Session s = threeRobots();
  ASSERT_EQ(s.pointCount(), 12u);
  const LabelLayer hand = codes({1, 2, 3, 0, 1, 0, 0, 0, 4, 4, 0, 1});
  EXPECT_EQ(shownCount(shownPoints(s, hand, {})), 12u);
  ViewFilter hide;
  hide.hideLabeled = true;
  EXPECT_EQ(shownCount(shownPoints(s, hand, hide)), 5u);  // the unknown ones: 3, 5, 6, 7, 10
  ViewFilter ghosts;
  ghosts.onlyClass = {LabelClass::Kind::Ghost};
  EXPECT_EQ(shownCount(shownPoints(s, hand, ghosts)), 4u);
  ViewFilter ghostsOf2;
  ghostsOf2.onlyClass = LabelClass::ghostOf(2);
  EXPECT_EQ(shownPoints(s, hand, ghostsOf2), (Mask{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0}));
  ViewFilter robot1;
  robot1.robot = 1;
  EXPECT_EQ(shownPoints(s, hand, robot1), (Mask{0, 0, 0, 0, 1, 1, 1, 1, 0, 0, 0, 0}));
  ViewFilter frame2Unlabeled;
  frame2Unlabeled.frame = 2;
  frame2Unlabeled.hideLabeled = true;
  EXPECT_EQ(shownPoints(s, hand, frame2Unlabeled), (Mask{0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0}));
  // No hand labels yet: every point counts as unknown.
  EXPECT_EQ(shownCount(shownPoints(s, LabelLayer{}, hide)), 12u);
  ViewFilter badRobot;
  badRobot.robot = 3;
  EXPECT_THROW(shownPoints(s, hand, badRobot), std::invalid_argument);
  EXPECT_THROW(shownPoints(s, codes({0, 1}), {}), std::invalid_argument);
}

TEST(LabelProposals, MaskBecomesProposalsKeptApartAndConfirmed) {
  const Session s = threeRobots();
  Mask keep(12, 1);
  keep[0] = 0;  // seen by robot 0 next to robot 1
  keep[1] = 0;  // seen by robot 0 next to robot 2
  keep[5] = 0;  // seen by robot 1 at (2.1, 2): robots 0 and 2 equally far; the lower index wins
  const LabelLayer proposed = proposeLabels(s, keep);
  EXPECT_EQ(proposed.codes[0], label::ghostOf(1));
  EXPECT_EQ(proposed.codes[1], label::ghostOf(2));
  EXPECT_EQ(proposed.codes[5], label::ghostOf(0));  // never robot 1, which scanned it
  EXPECT_EQ(proposed.countStatic(), 9u);
  EXPECT_THROW(proposeLabels(s, Mask(3, 1)), std::invalid_argument);

  // Hand labels stay as they are until proposals are confirmed.
  LabelLayer hand = codes({0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  EXPECT_EQ(labelState(hand.codes[0], proposed.codes[0]), LabelState::Proposed);
  EXPECT_EQ(labelState(hand.codes[1], proposed.codes[1]), LabelState::Confirmed);
  EXPECT_EQ(labelState(0, 0), LabelState::Unlabeled);

  // Confirming a selection only touches selected unknown points.
  const auto sel = select::Selection::fromIndices(12, {0, 1, 2});
  const LabelChange some = confirmProposals(hand, proposed, &sel);
  EXPECT_EQ(some.pointCount(), 2u);  // 0 and 2; 1 is confirmed already
  some.apply(hand);
  EXPECT_EQ(hand.codes[0], label::ghostOf(1));
  EXPECT_EQ(hand.codes[1], label::kStatic);
  EXPECT_EQ(hand.codes[2], label::kStatic);
  // All the rest.
  const LabelChange rest = confirmProposals(hand, proposed);
  EXPECT_EQ(rest.pointCount(), 9u);
  rest.apply(hand);
  EXPECT_EQ(hand.countUnknown(), 0u);
  // Overwriting: point 1 (confirmed static, proposed ghost of 2).
  EXPECT_EQ(confirmProposals(hand, proposed, nullptr, true).pointCount(), 1u);
}

TEST(LabelConfusionCounts, HandAgainstTruth) {
  const LabelLayer truth = codes({1, 1, 1, 1, 2, 2, 3, 3, 0, 1});
  const LabelLayer hand  = codes({1, 1, 2, 0, 2, 1, 2, 3, 1, 1});
  const LabelConfusion c(truth, hand);
  EXPECT_EQ(c.points(), 10u);
  EXPECT_EQ(c.count(1, 1), 3u);
  EXPECT_EQ(c.count(1, 2), 1u);
  EXPECT_EQ(c.count(1, 0), 1u);
  EXPECT_EQ(c.count(2, 2), 1u);
  EXPECT_EQ(c.count(2, 1), 1u);
  EXPECT_EQ(c.count(3, 2), 1u);
  EXPECT_EQ(c.count(3, 3), 1u);
  EXPECT_EQ(c.count(0, 1), 1u);
  EXPECT_EQ(c.codes(), (std::vector<LabelCode>{0, 1, 2, 3}));
  const ConfusionSummary s = c.summary();
  EXPECT_EQ(s.staticAsStatic, 3u);
  EXPECT_EQ(s.staticAsGhost, 1u);
  EXPECT_EQ(s.ghostAsStatic, 1u);
  EXPECT_EQ(s.ghostAsGhost, 3u);
  EXPECT_EQ(s.wrongRobot, 1u);
  EXPECT_EQ(s.unlabeled, 1u);
  EXPECT_EQ(s.referenceUnknown, 1u);
  EXPECT_EQ(s.compared(), 8u);
  EXPECT_DOUBLE_EQ(s.agreement(), 6.0 / 8.0);
  // Kappa: po = 0.75, both sides 4/8 ghost -> pe = 0.5 -> (0.75 - 0.5) / 0.5.
  EXPECT_DOUBLE_EQ(s.kappa(), 0.5);
  EXPECT_THROW(LabelConfusion(truth, codes({1})), std::invalid_argument);
}

TEST(LabelAssign, ChangeToTargetLayerIsUndoable) {
  LabelLayer current = codes({0, 0, 1, 1, 2});
  const LabelLayer target = codes({0, 1, 1, 0, 3});
  const LabelChange c = changeTo(current, target, "import");
  EXPECT_EQ(c.pointCount(), 3u);
  c.apply(current);
  EXPECT_EQ(current.codes, target.codes);
  c.revert(current);
  EXPECT_EQ(current.codes, codes({0, 0, 1, 1, 2}).codes);
  EXPECT_EQ(labelName(label::ghostOf(7)), "ghost of robot 7");
}
