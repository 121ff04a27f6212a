// The run history: runs in order with their parameters and metrics, the bar chart's data.
#include <gtest/gtest.h>

#include "core/analysis/RunHistory.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/VfaFilter.h"

using namespace ghostlab;

namespace {
FilterEvaluation evalOf(std::size_t ghosts, std::size_t ghostsRemoved, std::size_t others, std::size_t othersRemoved) {
  FilterEvaluation e;
  e.counts.ghosts = ghosts;
  e.counts.ghostsRemoved = ghostsRemoved;
  e.counts.others = others;
  e.counts.othersRemoved = othersRemoved;
  e.counts.points = ghosts + others;
  e.counts.removed = ghostsRemoved + othersRemoved;
  return e;
}
}  // namespace

TEST(AnalysisRunHistory, RecordsRunsWithACopyOfTheirParameters) {
  RunHistory h;
  FrequencyFilter f;
  f.params.k = 0.25f;
  const std::uint64_t a = h.add(f, evalOf(10, 5, 100, 10));
  f.params.k = 1.5f;  // editing the filter afterwards does not change the recorded run
  const std::uint64_t b = h.add(f, evalOf(10, 9, 100, 1), "hand");
  EXPECT_EQ(a, 1u);
  EXPECT_EQ(b, 2u);
  ASSERT_EQ(h.size(), 2u);
  EXPECT_EQ(h.runs()[0].filter, "frequency");
  EXPECT_FLOAT_EQ(dynamic_cast<const FrequencyFilter&>(*h.runs()[0].params).params.k, 0.25f);
  EXPECT_FLOAT_EQ(dynamic_cast<const FrequencyFilter&>(*h.runs()[1].params).params.k, 1.5f);
  EXPECT_EQ(h.runs()[1].labels, "hand");
  // Best by AA: run 2 (SA 99, DA 90) beats run 1 (SA 90, DA 50).
  ASSERT_NE(h.bestByAa(), nullptr);
  EXPECT_EQ(h.bestByAa()->id, 2u);
  const auto bars = h.removedBars();
  ASSERT_EQ(bars.size(), 2u);
  EXPECT_EQ(bars[0].label, "#1 frequency");
  EXPECT_DOUBLE_EQ(bars[0].ghostsRemovedPct, 50.0);
  EXPECT_DOUBLE_EQ(bars[0].otherRemovedPct, 10.0);
  EXPECT_DOUBLE_EQ(bars[1].ghostsRemovedPct, 90.0);
  EXPECT_DOUBLE_EQ(bars[1].otherRemovedPct, 1.0);
  // Ids are never reused.
  EXPECT_TRUE(h.remove(1));
  EXPECT_FALSE(h.remove(1));
  EXPECT_EQ(h.find(1), nullptr);
  EXPECT_EQ(h.add(VfaFilter{}, evalOf(1, 1, 1, 0)), 3u);
  EXPECT_EQ(h.find(3)->filter, "vfa");
  h.clear();
  EXPECT_TRUE(h.empty());
  EXPECT_EQ(h.bestByAa(), nullptr);
}
