#include "core/labels/HandLabeling.h"

#include "core/labels/LabelAssignment.h"
#include "core/labels/LabelProposal.h"

namespace ghostlab::labels {

HandLabeling::HandLabeling(Session& session, std::size_t historyBudget)
    : session_(session), history_(historyBudget) {}

bool HandLabeling::assign(const select::Selection& selection, LabelCode code) {
  LabelLayer& layer = session_.editHandLabels();
  return history_.apply(layer, assignLabel(layer, selection, code));
}

bool HandLabeling::replace(const LabelLayer& labels, const std::string& description) {
  LabelLayer& layer = session_.editHandLabels();
  const bool changed = history_.apply(layer, changeTo(layer, labels, description));
  // The values of no class come along (written back while their points stay unknown); an
  // undo keeps them, harmless where the points are labeled again.
  const bool foreignChanged = layer.foreign != labels.foreign;
  layer.foreign = labels.foreign;
  return changed || foreignChanged;
}

bool HandLabeling::apply(LabelChange change) { return history_.apply(session_.editHandLabels(), std::move(change)); }

bool HandLabeling::undo() { return history_.undo(session_.editHandLabels()); }
bool HandLabeling::redo() { return history_.redo(session_.editHandLabels()); }

void HandLabeling::propose(const Mask& keep) { proposed_ = proposeLabels(session_, keep); }

bool HandLabeling::confirm(const select::Selection* only) {
  if (proposed_.empty()) return false;
  LabelLayer& layer = session_.editHandLabels();
  if (proposed_.size() != layer.size()) {  // the session grew since: proposals cover its start
    LabelLayer grown = proposed_;
    grown.codes.resize(layer.size(), label::kUnknown);
    return history_.apply(layer, confirmProposals(layer, grown, only));
  }
  return history_.apply(layer, confirmProposals(layer, proposed_, only));
}

}  // namespace ghostlab::labels
