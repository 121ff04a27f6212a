#pragma once
// One label edit as the history stores it: the points it changed, as runs of consecutive
// indices sharing the same old and new code (index + old/new code runs), never a copy of
// the whole label array. A rectangle over one frame's unlabeled points is one run.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/model/Labels.h"

namespace ghostlab::labels {

struct LabelRun {
  std::uint32_t first = 0;  // first point
  std::uint32_t count = 0;  // consecutive points
  LabelCode before = label::kUnknown;
  LabelCode after = label::kUnknown;
  bool operator==(const LabelRun&) const = default;
};

class LabelChange {
 public:
  LabelChange() = default;
  explicit LabelChange(std::string description) : description_(std::move(description)) {}

  /// Records that point i goes from `before` to `after`. Indices must ascend from call to
  /// call (std::invalid_argument otherwise); a point whose code stays is ignored.
  void record(std::uint32_t i, LabelCode before, LabelCode after);

  const std::string& description() const { return description_; }
  void setDescription(std::string d) { description_ = std::move(d); }
  const std::vector<LabelRun>& runs() const { return runs_; }
  std::size_t pointCount() const { return points_; }
  bool empty() const { return points_ == 0; }
  /// Bytes this change holds (what the history's memory budget counts).
  std::size_t memoryBytes() const;

  /// Writes the new codes into `layer`. Throws std::logic_error, leaving the layer as it
  /// was, when a run lies beyond the layer or a point does not hold its recorded old code
  /// (the history and the layer are out of step).
  void apply(LabelLayer& layer) const;
  /// Writes the old codes back (same checks against the new codes).
  void revert(LabelLayer& layer) const;

 private:
  void write(LabelLayer& layer, bool forward) const;
  std::string description_;
  std::vector<LabelRun> runs_;
  std::size_t points_ = 0;
  std::int64_t last_ = -1;
};

}  // namespace ghostlab::labels
