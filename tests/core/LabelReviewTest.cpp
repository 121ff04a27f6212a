#include "core/labels/LabelReview.h"

#include <gtest/gtest.h>

#include "core/labels/EditHistory.h"
#include "core/labels/LabelMerge.h"

namespace ghostlab::labels {
namespace label_review_test {

constexpr LabelCode U = label::kUnknown, S = label::kStatic, G0 = label::ghostOf(0), G1 = label::ghostOf(1);

FusedCloud cloudOf(const std::vector<Eigen::Vector3f>& pts) {
  FusedCloud c;
  for (const auto& p : pts) c.xyz.insert(c.xyz.end(), {p.x(), p.y(), p.z()});
  return c;
}

// Points 0..6: 1 2 3 a chain 4 cm apart (one cluster), 5 6 3 cm apart 1 m away (another);
// 0 and 4 agreed. A and B differ at 1 2 3 5 6.
//   point  0  1  2  3  4  5  6
//   A      S  S  S  G0 S  G1 G1
//   B      S  G0 G0 G0 S  S  S   (3: A and B agree -> not disputed)
const FusedCloud kCloud = cloudOf({{0, 0, 0}, {1.00f, 0, 0}, {1.04f, 0, 0}, {1.08f, 0, 0}, {1.5f, 0, 0},
                                   {2.0f, 0, 0}, {2.0f, 0.03f, 0}});
const LabelLayer kA{{S, S, S, G0, S, G1, G1}, {}};
const LabelLayer kB{{S, G0, G0, G0, S, S, S}, {}};

TEST(LabelReview, StepsThroughClustersLargestFirstAndSettlesThemAsLabelEdits) {
  const MergeResult m = mergeLabels({&kA, &kB}, MergePolicy::Review, {"a.label", "b.label"});
  ASSERT_EQ(m.review->points, (std::vector<std::uint32_t>{1, 2, 5, 6}));
  LabelLayer labels = m.merged;
  LabelReview r(*m.review, kCloud);
  // 1 2 are 4 cm apart: one cluster; 5 6 another; a tie of size: the lower first member first.
  ASSERT_EQ(r.clusters().size(), 2u);
  EXPECT_EQ(r.pointsOf(0), (std::vector<std::uint32_t>{1, 2}));
  EXPECT_EQ(r.pointsOf(1), (std::vector<std::uint32_t>{5, 6}));
  EXPECT_EQ(r.current(), 0u);
  EXPECT_EQ(r.settledCount(), 0u);

  EditHistory h;
  ASSERT_TRUE(h.apply(labels, r.takeSource(1, labels)));  // cluster 1 takes B: G0 G0
  r.follow(labels);
  EXPECT_EQ(labels.codes, (std::vector<LabelCode>{S, G0, G0, G0, S, U, U}));
  EXPECT_EQ(r.settledCount(), 2u);
  EXPECT_TRUE(r.clusterSettled(0));
  EXPECT_FALSE(r.clusterSettled(1));
  ASSERT_TRUE(r.nextUnsettled());
  EXPECT_EQ(r.current(), 1u);
  ASSERT_TRUE(h.apply(labels, r.takeClass(S, labels)));  // cluster 2 takes static
  r.follow(labels);
  EXPECT_EQ(r.settledCount(), 4u);
  EXPECT_FALSE(r.nextUnsettled());  // nothing left: stays
  EXPECT_EQ(r.current(), 1u);

  // Undo unsettles: the progress follows the labels.
  ASSERT_TRUE(h.undo(labels));
  r.follow(labels);
  EXPECT_EQ(r.settledCount(), 2u);
  const ReviewState snap = r.snapshot();
  EXPECT_EQ(snap.settled, (std::vector<std::uint8_t>{1, 1, 0, 0}));
  EXPECT_EQ(snap.cluster, 1u);

  EXPECT_EQ(snap.radius, LabelReview::kDefaultRadius);  // started with none: the default became its radius

  // A review resumed from the snapshot is at the same cluster with the same progress.
  const LabelReview resumed(snap, kCloud);
  EXPECT_EQ(resumed.current(), 1u);
  EXPECT_EQ(resumed.settledCount(), 2u);
  // ... even when the default is now another radius: with 3 mm, 1 and 2 (4 cm apart) would be
  // two clusters and cluster 2 another piece; the snapshot's 5 cm keeps the same two.
  const LabelReview kept(snap, kCloud, 0.003f);
  EXPECT_EQ(kept.radius(), LabelReview::kDefaultRadius);
  ASSERT_EQ(kept.clusters().size(), 2u);
  EXPECT_EQ(kept.current(), 1u);
  EXPECT_EQ(kept.pointsOf(1), (std::vector<std::uint32_t>{5, 6}));
  ReviewState fresh = *m.review;
  fresh.radius = 0;
  EXPECT_EQ(LabelReview(fresh, kCloud, 0.003f).clusters().size(), 4u);  // the check that 3 mm does differ
}

TEST(LabelReview, StepWrapsAndAnAbstainingLabelerLeavesThePointAsItIs) {
  const LabelLayer c{{S, U, G1, G0, S, U, G1}, {}};
  const MergeResult m = mergeLabels({&kA, &kB, &c}, MergePolicy::Review, {"a", "b", "c"});
  LabelReview r(*m.review, kCloud);
  EXPECT_TRUE(r.step(-1));
  EXPECT_EQ(r.current(), r.clusters().size() - 1);
  EXPECT_TRUE(r.step(1));
  EXPECT_EQ(r.current(), 0u);
  // C abstains at 1: taking C gives 2 its G1 and leaves 1 unknown (not settled).
  LabelLayer labels = m.merged;
  ASSERT_EQ(r.pointsOf(0), (std::vector<std::uint32_t>{1, 2}));
  const LabelChange ch = r.takeSource(2, labels);
  EXPECT_EQ(ch.pointCount(), 1u);
  ch.apply(labels);
  r.follow(labels);
  EXPECT_EQ(r.settledCount(), 1u);
  EXPECT_THROW(r.takeSource(3, labels), std::invalid_argument);
}

TEST(LabelReview, AnInconsistentStateIsRefused) {
  ReviewState st;
  st.sources = {"a", "b"};
  st.points = {1, 2};
  st.labels = {{S, S}, {G0}};
  st.settled = {0, 0};
  EXPECT_THROW(LabelReview(st, kCloud), std::invalid_argument);
  st.labels = {{S, S}, {G0, G0}};
  st.points = {1, 70};
  EXPECT_THROW(LabelReview(st, kCloud), std::invalid_argument);
  st.points = {1, 2};
  EXPECT_NO_THROW(LabelReview(st, kCloud));
  EXPECT_THROW(LabelReview(st, kCloud, 0.0f), std::invalid_argument);  // no radius in the state, none given
}

}  // namespace label_review_test
}  // namespace ghostlab::labels
