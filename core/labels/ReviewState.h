#pragma once
// A merged label file's review (ghostlab labels merge --policy review): the points the
// labelers disputed, what each labeler said there, which of them are settled, and where
// the review is. Kept in the merged file's sidecar so a review can stop and resume.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/Labels.h"

namespace ghostlab::labels {

struct ReviewState {
  std::vector<std::string> sources;             // the merged label files, A first
  std::vector<std::uint32_t> points;            // disputed points, ascending
  std::vector<std::vector<LabelCode>> labels;   // labels[s][k]: source s's label at points[k]
  std::vector<std::uint8_t> settled;            // per disputed point: 1 once decided
  std::uint32_t cluster = 0;                    // the cluster the review was at
  /// The radius (m) the clusters were made with when the review started; 0: none yet (a
  /// merge's file before its review is opened). Kept so a resumed review makes the same
  /// clusters, and its `cluster` is the same piece, whatever the window's default is then.
  float radius = 0;
  bool operator==(const ReviewState&) const = default;

  std::size_t settledCount() const { return std::size_t(std::count(settled.begin(), settled.end(), std::uint8_t(1))); }
  /// Points, sources, labels and settled agree in size; false for a state read from a
  /// sidecar that does not.
  bool consistent() const {
    if (settled.size() != points.size() || labels.size() != sources.size()) return false;
    for (const auto& l : labels)
      if (l.size() != points.size()) return false;
    return std::is_sorted(points.begin(), points.end()) &&
           std::adjacent_find(points.begin(), points.end()) == points.end();
  }
};

}  // namespace ghostlab::labels
