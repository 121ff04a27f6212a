// The hand-labeling state over a session: edits, imports and confirmed proposals all undo.
#include <gtest/gtest.h>

#include "core/labels/HandLabeling.h"

using namespace ghostlab;
using namespace ghostlab::labels;
using ghostlab::select::Selection;

namespace {
// Two robots at (1, 1) and (3, 1), one frame each, 3 points each.
Session twoRobots() {
  Session s;
  for (int r = 0; r < 2; ++r) {
    Robot rb;
    rb.id = r;
    s.robots.push_back(rb);
  }
  for (int r = 0; r < 2; ++r) {
    FrameData f;
    f.meta.robot = r;
    f.meta.estimate = Pose2{1.0 + 2.0 * r, 1.0, 0};
    for (int k = 0; k < 3; ++k) f.points.xyz.insert(f.points.xyz.end(), {2.0f, 2.0f + float(k), 0.5f});
    s.append(std::move(f), PoseSource::AsGiven);
  }
  return s;
}
}  // namespace

TEST(LabelHandLabeling, EditsImportsAndProposalsAreUndoable) {
  Session s = twoRobots();
  HandLabeling hl(s);
  EXPECT_FALSE(s.hasHandLabels());
  EXPECT_FALSE(hl.modified());

  ASSERT_TRUE(hl.assign(Selection::fromIndices(6, {0, 1}), label::kStatic));
  EXPECT_TRUE(s.hasHandLabels());
  EXPECT_EQ(s.handLabels().countStatic(), 2u);
  EXPECT_TRUE(hl.modified());
  hl.markSaved();
  EXPECT_FALSE(hl.modified());

  // Proposals: robot 0's point 2 and robot 1's point 3 removed by a filter.
  hl.propose(Mask{1, 1, 0, 0, 1, 1});
  EXPECT_EQ(hl.proposed().codes, (std::vector<LabelCode>{1, 1, label::ghostOf(1), label::ghostOf(0), 1, 1}));
  EXPECT_EQ(s.handLabels().countUnknown(), 4u);  // hand labels untouched
  const Selection some = Selection::fromIndices(6, {2, 3});
  ASSERT_TRUE(hl.confirm(&some));
  EXPECT_EQ(s.handLabels().codes[2], label::ghostOf(1));
  EXPECT_EQ(s.handLabels().countUnknown(), 2u);

  LabelLayer imported{{0, 0, 0, 0, 0, 1}};
  ASSERT_TRUE(hl.replace(imported, "import hand.label"));
  EXPECT_EQ(s.handLabels().codes, imported.codes);
  EXPECT_EQ(hl.history().undoDescription(), "import hand.label");
  EXPECT_THROW(hl.replace(LabelLayer{{0}}, "short"), std::invalid_argument);

  ASSERT_TRUE(hl.undo());  // the import
  EXPECT_EQ(s.handLabels().codes[2], label::ghostOf(1));
  ASSERT_TRUE(hl.undo());  // the confirmation
  EXPECT_EQ(s.handLabels().countUnknown(), 4u);
  EXPECT_FALSE(hl.modified());  // back at the saved state
  ASSERT_TRUE(hl.undo());
  EXPECT_EQ(s.handLabels().countUnknown(), 6u);
  EXPECT_FALSE(hl.undo());
  ASSERT_TRUE(hl.redo());
  EXPECT_EQ(s.handLabels().countStatic(), 2u);
}
