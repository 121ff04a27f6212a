#pragma once
// The analyst's run history: every filter run with the parameters it ran with and its
// metrics (the paper's four - ghosts removed %, other points removed %, % improvement in
// floor-plane error and in plane inliers - SA, DA, AA, HA, % filtered and time), in run
// order, for the comparison table, the bar chart of ghosts and other points removed per
// run, and the exported reports (io/RunReport).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/filters/Filter.h"
#include "core/metrics/FilterEvaluation.h"

namespace ghostlab {

struct RunRecord {
  std::uint64_t id = 0;                 // 1, 2, ... in run order; never reused
  std::string filter;                   // the filter's name as run ("vfa", a pipeline's name)
  std::shared_ptr<const Filter> params; // a copy of the filter as it ran (its parameters)
  std::string labels = "truth";         // what it was measured against: "truth" or "hand"
  FilterEvaluation eval;
};

/// One bar pair of the chart.
struct RemovedBar {
  std::uint64_t run = 0;
  std::string label;  // "#3 vfa"
  double ghostsRemovedPct = 0, otherRemovedPct = 0;
};

class RunHistory {
 public:
  /// Records a run (the filter is copied); returns its id.
  std::uint64_t add(const Filter& filter, const FilterEvaluation& eval, const std::string& labels = "truth");
  const std::vector<RunRecord>& runs() const { return runs_; }
  std::size_t size() const { return runs_.size(); }
  bool empty() const { return runs_.empty(); }
  /// Null when no run has that id.
  const RunRecord* find(std::uint64_t id) const;
  /// False when no run has that id.
  bool remove(std::uint64_t id);
  void clear() { runs_.clear(); }
  /// The run with the highest AA (the earliest on ties); null when empty.
  const RunRecord* bestByAa() const;
  std::vector<RemovedBar> removedBars() const;

 private:
  std::vector<RunRecord> runs_;
  std::uint64_t next_ = 1;
};

}  // namespace ghostlab
