#pragma once
// The review mode's model: a merge's disputed points (ReviewState) grouped into clusters
// (DisputeClusters, largest first), the cluster under review, and the decisions as label
// edits. A disputed point is settled once the labels under review give it a class (taking
// A's, B's or another class's label); undoing the edit unsettles it again, so the progress
// always follows the labels and their undo history.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/labels/DisputeClusters.h"
#include "core/labels/LabelChange.h"
#include "core/labels/ReviewState.h"
#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab::labels {

class LabelReview {
 public:
  /// Neighbours closer than this are one cluster (m): a few centimetres join a shifted
  /// boundary's strip or a missed ghost band into one piece, and keep apart pieces that a
  /// reviewer decides apart.
  static constexpr float kDefaultRadius = 0.05f;

  /// The clusters are made with the state's radius; `radius` is for a state that has none
  /// (a review started now), and becomes its radius. Throws std::invalid_argument for an
  /// inconsistent state, points outside the cloud or a radius that is not above 0.
  LabelReview(ReviewState state, const FusedCloud& cloud, float radius = kDefaultRadius);

  const ReviewState& state() const { return state_; }
  const std::vector<DisputeCluster>& clusters() const { return clusters_; }
  std::size_t sourceCount() const { return state_.sources.size(); }
  /// The radius the clusters were made with (m).
  float radius() const { return state_.radius; }

  /// The cluster under review (0 when there is none).
  std::size_t current() const { return current_; }
  void go(std::size_t cluster);
  /// One cluster forward / back (wrapping); false when there are no clusters.
  bool step(int delta);
  /// The next cluster after the current one (wrapping) with a point not settled; false,
  /// staying, when every point is settled.
  bool nextUnsettled();

  /// Settled flags from the labels under review: a disputed point is settled when its label
  /// is known. Call after every label edit (undo and redo included).
  void follow(const LabelLayer& labels);
  std::size_t settledCount() const { return settled_; }
  std::size_t disputedCount() const { return state_.points.size(); }
  bool clusterSettled(std::size_t cluster) const;
  /// Fused indices of a cluster's points, ascending.
  std::vector<std::uint32_t> pointsOf(std::size_t cluster) const;

  /// The edit giving the current cluster's points source `s`'s labels (a point where that
  /// source abstained keeps its label), or `code` everywhere, against `labels`.
  LabelChange takeSource(std::size_t s, const LabelLayer& labels) const;
  LabelChange takeClass(LabelCode code, const LabelLayer& labels) const;

  /// The state to keep in the merged file's sidecar: settled flags and the current cluster.
  ReviewState snapshot() const;

 private:
  ReviewState state_;
  std::vector<DisputeCluster> clusters_;
  std::size_t current_ = 0;
  std::size_t settled_ = 0;
};

}  // namespace ghostlab::labels
