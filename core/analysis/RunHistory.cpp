#include "core/analysis/RunHistory.h"

#include <algorithm>

namespace ghostlab {

std::uint64_t RunHistory::add(const Filter& filter, const FilterEvaluation& eval, const std::string& labels) {
  RunRecord r;
  r.id = next_++;
  r.filter = filter.name();
  r.params = std::shared_ptr<const Filter>(filter.clone());
  r.labels = labels;
  r.eval = eval;
  runs_.push_back(std::move(r));
  return runs_.back().id;
}

const RunRecord* RunHistory::find(std::uint64_t id) const {
  for (const auto& r : runs_)
    if (r.id == id) return &r;
  return nullptr;
}

bool RunHistory::remove(std::uint64_t id) {
  const auto it = std::find_if(runs_.begin(), runs_.end(), [&](const RunRecord& r) { return r.id == id; });
  if (it == runs_.end()) return false;
  runs_.erase(it);
  return true;
}

const RunRecord* RunHistory::bestByAa() const {
  const RunRecord* best = nullptr;
  for (const auto& r : runs_)
    if (!best || r.eval.counts.aa() > best->eval.counts.aa()) best = &r;
  return best;
}

std::vector<RemovedBar> RunHistory::removedBars() const {
  std::vector<RemovedBar> out;
  for (const auto& r : runs_)
    out.push_back({r.id, "#" + std::to_string(r.id) + " " + r.filter, r.eval.counts.ghostsRemovedPct(),
                   r.eval.counts.otherRemovedPct()});
  return out;
}

}  // namespace ghostlab
