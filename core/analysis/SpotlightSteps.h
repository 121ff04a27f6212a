#pragma once
// The automatic spotlight construction shown step by step: one step per slice (robot,
// frame, horizontal or vertical slice), with the slice's points, the d % most distant ones
// chosen, and the box they bound; the last view is the merged result. The construction is
// core/filters/SpotlightBuilder's own (its trace), so what is shown is what the VFA runs.
#include <cstddef>
#include <string>
#include <vector>

#include "core/analysis/SpotlightSet.h"
#include "core/filters/SpotlightBuilder.h"

namespace ghostlab {

class SpotlightSteps {
 public:
  SpotlightSteps() = default;
  /// Runs the construction with a trace. Throws std::invalid_argument for bad parameters.
  static SpotlightSteps build(const Session& session, const SpotlightParams& params, const Mask* active = nullptr);

  std::size_t stepCount() const { return trace_.slices.size(); }
  const SpotlightSlice& step(std::size_t i) const { return trace_.slices.at(i); }
  /// The slice boxes of steps 0..i (before merging), in step order: what the view shows
  /// after step i.
  std::vector<Eigen::AlignedBox3f> boxesThrough(std::size_t i) const;
  /// The merged boxes (the SPF the filter uses).
  const std::vector<Eigen::AlignedBox3f>& result() const { return trace_.boxes; }
  /// The result as an editable set (the analyst's starting point).
  SpotlightSet toSet() const { return SpotlightSet(trace_.boxes); }
  /// One line for step i: "robot 0 frame 12: horizontal slice 2 of 4, 340 points, 68 most
  /// distant, box x [3.95, 4.05]" (the thin axis of the box), or "... no box (too few points)".
  std::string describe(std::size_t i) const;
  const SpotlightParams& params() const { return params_; }

 private:
  SpotlightTrace trace_;
  SpotlightParams params_;
};

const char* toString(SpotlightSlice::Kind k);

}  // namespace ghostlab
