#pragma once
// Pre-labeling: a filter's (or pipeline's) keep/remove mask turned into PROPOSED labels, a
// layer kept apart from the confirmed hand labels. The person then confirms proposals (all,
// or a selection) into the hand labels as one undoable edit, and corrects the rest by hand.
#include "core/labels/LabelChange.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"
#include "core/select/Selection.h"

namespace ghostlab::labels {

/// Proposed labels from `keep` (1 = keep, 0 = remove, one per fused point): a kept point is
/// proposed static; a removed one a ghost of the robot nearest to it (in the plane, from
/// the estimated poses at the time of the point's frame) among the robots other than the
/// one that scanned it (ties go to the lower index). With no other robot posed (one-robot logs) a removed point is
/// proposed a ghost of robot 0, the dynamic class of single-sensor benchmarks.
/// Throws std::invalid_argument when the mask size differs from the session's points.
LabelLayer proposeLabels(const Session& session, const Mask& keep);

/// Where a point stands in the labeling view.
enum class LabelState : std::uint8_t {
  Unlabeled,  // no confirmed label, no proposal
  Proposed,   // no confirmed label, a proposal waits
  Confirmed,  // a hand label exists (whatever was proposed)
};
inline LabelState labelState(LabelCode confirmed, LabelCode proposed) {
  if (label::isKnown(confirmed)) return LabelState::Confirmed;
  return label::isKnown(proposed) ? LabelState::Proposed : LabelState::Unlabeled;
}

/// The change that copies proposals into the hand labels: at the selected points (every
/// point when `only` is null) whose hand label is unknown, or at every such point with a
/// proposal when overwriteConfirmed is set. Throws std::invalid_argument on size
/// differences.
LabelChange confirmProposals(const LabelLayer& hand, const LabelLayer& proposed,
                             const select::Selection* only = nullptr, bool overwriteConfirmed = false);

}  // namespace ghostlab::labels
