#pragma once
// The hand-labeling state of one session, as the window drives it: the session's hand
// labels, the edit history over them and the proposed labels from a filter, kept apart.
// Every change of the hand labels goes through here, so each one is undoable and the
// history always matches the layer.
#include <cstdint>
#include <string>

#include "core/labels/EditHistory.h"
#include "core/model/Session.h"
#include "core/select/Selection.h"

namespace ghostlab::labels {

class HandLabeling {
 public:
  /// Labels `session` (which must outlive this); its hand-label layer is created (all
  /// unknown) on the first edit.
  explicit HandLabeling(Session& session, std::size_t historyBudget = EditHistory::kDefaultBudget);

  /// Gives every selected point `code`. False when nothing changed.
  bool assign(const select::Selection& selection, LabelCode code);
  /// Replaces the hand labels with `labels` (an import, a recovered autosave) as one
  /// undoable edit; the layer takes labels.foreign too. Throws std::invalid_argument for
  /// another point count.
  bool replace(const LabelLayer& labels, const std::string& description);
  /// Applies an edit made against the current labels (a review's decision) as one undoable
  /// step. False when it changes nothing.
  bool apply(LabelChange change);
  bool undo();
  bool redo();

  /// Proposed labels from a filter's keep/remove mask (proposeLabels), replacing earlier
  /// proposals; the hand labels are not touched.
  void propose(const Mask& keep);
  void clearProposals() { proposed_.codes.clear(); }
  const LabelLayer& proposed() const { return proposed_; }
  bool hasProposals() const { return !proposed_.empty(); }
  /// Confirms proposals at the selected points (all when null) that have no hand label.
  bool confirm(const select::Selection* only = nullptr);

  /// The hand labels (empty before the first edit when the session had none).
  const LabelLayer& labels() const { return session_.handLabels(); }
  const EditHistory& history() const { return history_; }
  /// For the autosave and the "unsaved changes" prompt.
  std::uint64_t revision() const { return history_.revision(); }
  bool modified() const { return history_.modified(); }
  void markSaved() { history_.markSaved(); }

 private:
  Session& session_;
  EditHistory history_;
  LabelLayer proposed_;
};

}  // namespace ghostlab::labels
