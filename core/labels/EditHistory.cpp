#include "core/labels/EditHistory.h"

#include <algorithm>

namespace ghostlab::labels {

bool EditHistory::apply(LabelLayer& layer, LabelChange change) {
  if (change.empty()) return false;
  change.apply(layer);
  while (entries_.size() > cursor_) {  // the undone branch
    bytes_ -= entries_.back().change.memoryBytes();
    entries_.pop_back();
  }
  bytes_ += change.memoryBytes();
  entries_.push_back({nextId_++, std::move(change)});
  cursor_ = entries_.size();
  enforceBudget();
  return true;
}

bool EditHistory::undo(LabelLayer& layer) {
  if (!canUndo()) return false;
  entries_[cursor_ - 1].change.revert(layer);
  --cursor_;
  return true;
}

bool EditHistory::redo(LabelLayer& layer) {
  if (!canRedo()) return false;
  entries_[cursor_].change.apply(layer);
  ++cursor_;
  return true;
}

void EditHistory::clear() {
  const std::uint64_t now = nextId_++;
  entries_.clear();
  cursor_ = 0;
  bytes_ = 0;
  baseRevision_ = now;
  savedRevision_ = now;
}

std::string EditHistory::undoDescription() const {
  return canUndo() ? entries_[cursor_ - 1].change.description() : std::string();
}
std::string EditHistory::redoDescription() const {
  return canRedo() ? entries_[cursor_].change.description() : std::string();
}

void EditHistory::setBudget(std::size_t bytes) {
  budget_ = bytes;
  enforceBudget();
}

void EditHistory::enforceBudget() {
  // Redo entries go first (the future of an undone branch is the least likely to be
  // wanted), then the oldest applied edits. One edit always stays: the newest applied one,
  // or the next redo when everything is undone.
  while (bytes_ > budget_ && entries_.size() > std::max<std::size_t>(cursor_, 1)) {
    bytes_ -= entries_.back().change.memoryBytes();
    entries_.pop_back();
    ++evicted_;
  }
  while (bytes_ > budget_ && cursor_ > 1) {
    bytes_ -= entries_.front().change.memoryBytes();
    baseRevision_ = entries_.front().id;
    entries_.pop_front();
    --cursor_;
    ++evicted_;
  }
}

}  // namespace ghostlab::labels
