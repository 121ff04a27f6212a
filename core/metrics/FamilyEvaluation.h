#pragma once
// Filters measured over members of the scenario family (core/sim/ScenarioFamily.h): each
// seed is simulated, optionally turned into the log a benchmark-layout export would give
// (no robot ids: UnnamedLog.h), and every filter's keep mask is scored against the truth
// (SA / DA / AA, GhostCounts.h). Seeds run in parallel (TBB), each one's filters in order;
// the scores are the same whatever the threads.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/Progress.h"
#include "core/filters/Filter.h"
#include "core/metrics/GhostCounts.h"
#include "core/sim/ScenarioFamily.h"

namespace ghostlab {

struct FamilySeedResult {
  std::uint64_t seed = 0;
  bool unnamed = false;          // scored as the benchmark-layout log (no robot ids)
  sim::FamilyTeam team = sim::FamilyTeam::Mixed;
  int robots = 0;
  int inferredRobots = 0;        // unnamed logs: robots the pose tracks found
  double trackAgreement = 1.0;   // unnamed logs: share of scans given their true robot
  std::size_t points = 0, ghosts = 0;
  std::vector<GhostCounts> counts;   // one per filter
  std::vector<double> seconds;       // one per filter
  std::vector<std::string> notes;    // what the filters chose (occupancy calibration)
};

struct FamilyEvaluationOptions {
  bool named = true;     // score the session as simulated (robot ids known)
  bool unnamed = false;  // score the log without robot ids (benchmark layout)
};

/// Filters in the given order; seeds from `first` to `last` inclusive: one result per seed
/// and layout asked for (the named ones first, then the unnamed ones, each in seed order).
std::vector<FamilySeedResult> evaluateFamily(std::uint64_t first, std::uint64_t last,
                                             const std::vector<std::unique_ptr<Filter>>& filters,
                                             const FamilyEvaluationOptions& options = {},
                                             Progress* progress = nullptr);

struct FamilySummary {
  sim::FamilyTeam team = sim::FamilyTeam::Mixed;
  std::size_t seeds = 0;
  struct Scores {
    double meanSa = 0, meanDa = 0, meanAa = 0;
    double worstSa = 100, worstDa = 100, worstAa = 100;
    std::uint64_t worstAaSeed = 0;
  };
  std::vector<Scores> filters;  // one per filter
  double meanTrackAgreement = 1.0, worstTrackAgreement = 1.0;
};

/// Per team kind that occurs, in FamilyTeam order, then one row over all seeds (team Mixed,
/// seeds = all; `all` true).
struct FamilyTable {
  std::vector<FamilySummary> byTeam;
  FamilySummary all;
};
FamilyTable summarizeFamily(const std::vector<FamilySeedResult>& results, std::size_t filterCount);

}  // namespace ghostlab
