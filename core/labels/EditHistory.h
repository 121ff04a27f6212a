#pragma once
// Undo and redo of label edits. Each edit is kept as a LabelChange (runs of index + old/new
// code), so memory follows what was edited, not the cloud's size. Unlimited depth within a
// memory budget: past the budget the oldest edits are forgotten (they can no longer be
// undone). A new edit after an undo starts a new branch: the undone edits are dropped.
// The history also knows whether the labels differ from the last saved state.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "core/labels/LabelChange.h"
#include "core/model/Labels.h"

namespace ghostlab::labels {

class EditHistory {
 public:
  static constexpr std::size_t kDefaultBudget = std::size_t(256) << 20;  // 256 MiB

  explicit EditHistory(std::size_t budgetBytes = kDefaultBudget) : budget_(budgetBytes) {}

  /// Applies `change` to `layer` and records it (dropping any redo branch). An empty
  /// change is not recorded; returns false then. The newest edit is always kept, even
  /// when it alone exceeds the budget. Throws like LabelChange::apply.
  bool apply(LabelLayer& layer, LabelChange change);
  bool canUndo() const { return cursor_ > 0; }
  bool canRedo() const { return cursor_ < entries_.size(); }
  /// Reverts the newest applied edit; false when there is none.
  bool undo(LabelLayer& layer);
  /// Re-applies the edit undone last; false when there is none.
  bool redo(LabelLayer& layer);
  /// Forgets every edit (after loading other labels).
  void clear();

  std::size_t undoCount() const { return cursor_; }
  std::size_t redoCount() const { return entries_.size() - cursor_; }
  /// Description of what undo / redo would do ("" when nothing).
  std::string undoDescription() const;
  std::string redoDescription() const;

  std::size_t memoryBytes() const { return bytes_; }
  std::size_t budget() const { return budget_; }
  void setBudget(std::size_t bytes);
  /// Edits forgotten to stay within the budget since construction.
  std::size_t evictedCount() const { return evicted_; }

  /// An id of the current label state: it changes with every apply, undo and redo, and
  /// undo followed by redo returns to the same id.
  std::uint64_t revision() const { return cursor_ > 0 ? entries_[cursor_ - 1].id : baseRevision_; }
  /// The current state is the saved one (labels written to the session).
  void markSaved() { savedRevision_ = revision(); }
  /// The labels differ from the last saved state (ask before closing).
  bool modified() const { return revision() != savedRevision_; }

 private:
  struct Entry {
    std::uint64_t id;
    LabelChange change;
  };
  void enforceBudget();

  std::deque<Entry> entries_;
  std::size_t cursor_ = 0;  // entries_[0, cursor_) are applied
  std::size_t budget_;
  std::size_t bytes_ = 0;
  std::size_t evicted_ = 0;
  std::uint64_t nextId_ = 1;
  std::uint64_t baseRevision_ = 0;   // revision with every kept edit undone
  std::uint64_t savedRevision_ = 0;
};

}  // namespace ghostlab::labels
