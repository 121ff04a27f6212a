// Label changes as runs, and undo / redo / branch / memory budget of the edit history.
#include <gtest/gtest.h>

#include "core/labels/EditHistory.h"
#include "core/labels/LabelAssignment.h"

using namespace ghostlab;
using namespace ghostlab::labels;
using ghostlab::select::Selection;

namespace {
LabelLayer unknownLayer(std::size_t n) { return LabelLayer{std::vector<LabelCode>(n, label::kUnknown)}; }
Selection range(std::size_t n, std::uint32_t a, std::uint32_t b) {  // [a, b)
  std::vector<std::uint32_t> idx;
  for (std::uint32_t i = a; i < b; ++i) idx.push_back(i);
  return Selection::fromIndices(n, idx);
}
}  // namespace

TEST(EditHistoryChange, StoresRunsNotCopies) {
  LabelLayer layer = unknownLayer(1000);
  layer.codes[105] = label::kStatic;
  // Points 100..199 to ghost of robot 1: 100..104 and 106..199 were unknown, 105 static.
  const LabelChange c = assignLabel(layer, range(1000, 100, 200), label::ghostOf(1));
  EXPECT_EQ(c.pointCount(), 100u);
  ASSERT_EQ(c.runs().size(), 3u);
  EXPECT_EQ(c.runs()[0], (LabelRun{100, 5, label::kUnknown, label::ghostOf(1)}));
  EXPECT_EQ(c.runs()[1], (LabelRun{105, 1, label::kStatic, label::ghostOf(1)}));
  EXPECT_EQ(c.runs()[2], (LabelRun{106, 94, label::kUnknown, label::ghostOf(1)}));
  EXPECT_EQ(c.description(), "label 100 points ghost of robot 1");
  EXPECT_LT(c.memoryBytes(), 1000u);  // far less than the 1000-byte layer it edits, and independent of its size

  // Points already holding the code are not recorded.
  LabelLayer same = layer;
  c.apply(same);
  EXPECT_TRUE(assignLabel(same, range(1000, 100, 200), label::ghostOf(1)).empty());
  // Applying twice is out of step with the layer and refused, the layer untouched.
  EXPECT_THROW(c.apply(same), std::logic_error);
  EXPECT_EQ(same.codes[105], label::ghostOf(1));
  LabelChange bad;
  EXPECT_NO_THROW(bad.record(5, 0, 1));
  EXPECT_THROW(bad.record(5, 0, 1), std::invalid_argument);
}

TEST(EditHistoryUndo, EditUndoRedoBranch) {
  LabelLayer layer = unknownLayer(50);
  EditHistory h;
  EXPECT_FALSE(h.modified());
  EXPECT_TRUE(h.apply(layer, assignLabel(layer, range(50, 0, 10), label::kStatic)));      // A
  EXPECT_TRUE(h.apply(layer, assignLabel(layer, range(50, 5, 20), label::ghostOf(0))));   // B
  EXPECT_EQ(layer.countStatic(), 5u);
  EXPECT_EQ(layer.countGhosts(), 15u);
  EXPECT_TRUE(h.modified());
  EXPECT_EQ(h.undoDescription(), "label 15 points ghost of robot 0");

  const std::uint64_t afterB = h.revision();
  ASSERT_TRUE(h.undo(layer));  // B undone: A's 10 static back
  EXPECT_EQ(layer.countStatic(), 10u);
  EXPECT_EQ(layer.countGhosts(), 0u);
  EXPECT_EQ(h.redoDescription(), "label 15 points ghost of robot 0");
  ASSERT_TRUE(h.redo(layer));
  EXPECT_EQ(h.revision(), afterB);
  EXPECT_EQ(layer.countGhosts(), 15u);
  ASSERT_TRUE(h.undo(layer));
  ASSERT_TRUE(h.undo(layer));
  EXPECT_EQ(layer.countUnknown(), 50u);
  EXPECT_FALSE(h.undo(layer));
  EXPECT_FALSE(h.modified());  // back at the state it started from (never saved = initial)

  ASSERT_TRUE(h.redo(layer));  // A again
  EXPECT_EQ(h.redoCount(), 1u);
  // Branch: a new edit after an undo drops B.
  EXPECT_TRUE(h.apply(layer, assignLabel(layer, range(50, 40, 50), label::ghostOf(2))));  // C
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.undoCount(), 2u);
  EXPECT_EQ(layer.countStatic(), 10u);
  EXPECT_EQ(layer.countGhosts(), 10u);
  EXPECT_EQ(layer.codes[45], label::ghostOf(2));
  ASSERT_TRUE(h.undo(layer));
  ASSERT_TRUE(h.undo(layer));
  EXPECT_EQ(layer.countUnknown(), 50u);
  ASSERT_TRUE(h.redo(layer));
  ASSERT_TRUE(h.redo(layer));
  EXPECT_EQ(layer.codes[45], label::ghostOf(2));
  EXPECT_EQ(layer.codes[15], label::kUnknown);  // B's points stay unknown: B is gone
  EXPECT_FALSE(h.redo(layer));
  // An empty change is not recorded.
  EXPECT_FALSE(h.apply(layer, assignLabel(layer, range(50, 40, 50), label::ghostOf(2))));
  EXPECT_EQ(h.undoCount(), 2u);
}

TEST(EditHistoryUndo, SavedStateTracksRevisions) {
  LabelLayer layer = unknownLayer(10);
  EditHistory h;
  h.apply(layer, assignLabel(layer, range(10, 0, 3), label::kStatic));
  h.markSaved();
  EXPECT_FALSE(h.modified());
  h.apply(layer, assignLabel(layer, range(10, 3, 6), label::kStatic));
  EXPECT_TRUE(h.modified());
  h.undo(layer);
  EXPECT_FALSE(h.modified());
  h.undo(layer);
  EXPECT_TRUE(h.modified());
  h.redo(layer);
  EXPECT_FALSE(h.modified());
}

TEST(EditHistoryBudget, OldestEditsEvictedBeyondBudget) {
  LabelLayer layer = unknownLayer(10000);
  // Scattered points (every other index): one run per point, so each edit's size is known.
  auto everyOther = [&](std::uint32_t from) {
    std::vector<std::uint32_t> idx;
    for (std::uint32_t i = from; i < from + 200; i += 2) idx.push_back(i);
    return Selection::fromIndices(10000, idx);
  };
  const std::size_t oneEdit = assignLabel(layer, everyOther(0), label::kStatic).memoryBytes();
  EditHistory h(3 * oneEdit + oneEdit / 2);  // room for three edits
  for (std::uint32_t e = 0; e < 5; ++e)
    ASSERT_TRUE(h.apply(layer, assignLabel(layer, everyOther(e * 1000), label::kStatic)));
  EXPECT_EQ(h.undoCount(), 3u);
  EXPECT_EQ(h.evictedCount(), 2u);
  EXPECT_LE(h.memoryBytes(), h.budget());
  EXPECT_EQ(layer.countStatic(), 500u);
  while (h.undo(layer)) {
  }
  EXPECT_EQ(layer.countStatic(), 200u);  // the two evicted edits can no longer be undone
  EXPECT_EQ(layer.codes[0], label::kStatic);
  EXPECT_EQ(layer.codes[1000], label::kStatic);
  EXPECT_EQ(layer.codes[2000], label::kUnknown);

  // Shrinking the budget after undoing drops redo entries first, keeping the next one.
  h.setBudget(oneEdit);
  EXPECT_EQ(h.undoCount(), 0u);
  EXPECT_EQ(h.redoCount(), 1u);
  ASSERT_TRUE(h.redo(layer));
  EXPECT_EQ(layer.codes[2000], label::kStatic);

  // An edit larger than the whole budget is still kept (the newest is always undoable).
  EditHistory tiny(16);
  ASSERT_TRUE(tiny.apply(layer, assignLabel(layer, everyOther(5000), label::ghostOf(0))));
  ASSERT_TRUE(tiny.apply(layer, assignLabel(layer, everyOther(6000), label::ghostOf(0))));
  EXPECT_EQ(tiny.undoCount(), 1u);
  ASSERT_TRUE(tiny.undo(layer));
  EXPECT_EQ(layer.codes[6000], label::kUnknown);
  EXPECT_EQ(layer.codes[5000], label::ghostOf(0));
}
