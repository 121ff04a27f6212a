#include "core/labels/LabelMerge.h"

#include <gtest/gtest.h>

namespace ghostlab::labels {
namespace label_merge_test {

constexpr LabelCode U = label::kUnknown, S = label::kStatic, G0 = label::ghostOf(0), G1 = label::ghostOf(1);

// point  0  1  2  3  4  5
// A      S  S  G0 U  G1 U
// B      S  G0 G0 S  G0 U
// Agreed: 0 (S), 2 (G0), 3 (S: A abstains), 5 (none known). Disputed: 1, 4.
const LabelLayer kA{{S, S, G0, U, G1, U}, {}};
const LabelLayer kB{{S, G0, G0, S, G0, U}, {}};

TEST(LabelMerge, MajorityOfTwoLeavesEveryDisputeUnknown) {
  const MergeResult r = mergeLabels({&kA, &kB}, MergePolicy::Majority, {"a", "b"});
  EXPECT_EQ(r.merged.codes, (std::vector<LabelCode>{S, U, G0, S, U, U}));
  EXPECT_EQ(r.agreed, 4u);
  EXPECT_EQ(r.disputed, 2u);
  EXPECT_EQ(r.decided, 0u);
  EXPECT_FALSE(r.review.has_value());
}

TEST(LabelMerge, MajorityOfThree) {
  // C      S  G0 S  S  G1 U
  // 1: S G0 G0 -> G0; 2: G0 G0 S -> G0; 4: G1 G0 G1 -> G1.
  const LabelLayer c{{S, G0, S, S, G1, U}, {}};
  const MergeResult r = mergeLabels({&kA, &kB, &c}, MergePolicy::Majority, {"a", "b", "c"});
  EXPECT_EQ(r.merged.codes, (std::vector<LabelCode>{S, G0, G0, S, G1, U}));
  EXPECT_EQ(r.disputed, 3u);
  EXPECT_EQ(r.decided, 3u);
}

TEST(LabelMerge, AWinsTakesTheFirstKnownLabel) {
  const MergeResult r = mergeLabels({&kA, &kB}, MergePolicy::AWins, {"a", "b"});
  EXPECT_EQ(r.merged.codes, (std::vector<LabelCode>{S, S, G0, S, G1, U}));
  EXPECT_EQ(r.decided, 2u);
  // And the other way round.
  EXPECT_EQ(mergeLabels({&kB, &kA}, MergePolicy::AWins, {"b", "a"}).merged.codes,
            (std::vector<LabelCode>{S, G0, G0, S, G0, U}));
}

TEST(LabelMerge, ReviewKeepsEachDisputeWithEveryLabel) {
  const MergeResult r = mergeLabels({&kA, &kB}, MergePolicy::Review, {"a.label", "b.label"});
  EXPECT_EQ(r.merged.codes, (std::vector<LabelCode>{S, U, G0, S, U, U}));
  ASSERT_TRUE(r.review.has_value());
  const ReviewState& st = *r.review;
  EXPECT_EQ(st.sources, (std::vector<std::string>{"a.label", "b.label"}));
  EXPECT_EQ(st.points, (std::vector<std::uint32_t>{1, 4}));
  EXPECT_EQ(st.labels, (std::vector<std::vector<LabelCode>>{{S, G1}, {G0, G0}}));
  EXPECT_EQ(st.settled, (std::vector<std::uint8_t>{0, 0}));
  EXPECT_TRUE(st.consistent());
  EXPECT_EQ(st.settledCount(), 0u);
}

TEST(LabelMerge, BadInputIsRefused) {
  const LabelLayer shorter{{S}, {}};
  EXPECT_THROW(mergeLabels({&kA}, MergePolicy::Majority, {"a"}), std::invalid_argument);
  EXPECT_THROW(mergeLabels({&kA, &shorter}, MergePolicy::Majority, {"a", "b"}), std::invalid_argument);
  MergePolicy p;
  EXPECT_TRUE(parseMergePolicy("a-wins", p));
  EXPECT_EQ(p, MergePolicy::AWins);
  EXPECT_FALSE(parseMergePolicy("b-wins", p));
}

}  // namespace label_merge_test
}  // namespace ghostlab::labels
