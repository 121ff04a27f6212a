#pragma once
// `ghostlab eval --family A-B`: the scenario family's members A..B simulated and scored, and
// the table per team kind (mean and worst SA / DA / AA of every filter), as text or JSON.
#include <string>
#include <vector>

namespace ghostlab::app {

struct FamilyReportOptions {
  std::string range;                  // "A-B" or "A"
  std::vector<std::string> filters;   // names, presets or files; empty = all + recommended
  bool named = true;                  // score the sessions as simulated (robot ids known)
  bool unnamed = false;               // score the benchmark-layout logs (no robot ids)
  bool json = false;
  bool perSeed = false;               // text: one line per seed as well
};

/// Returns the exit code.
int runFamilyReport(const FamilyReportOptions& options);

}  // namespace ghostlab::app
