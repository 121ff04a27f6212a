#pragma once
// Run history tab: the comparison table of every run (filter, the paper's four metrics,
// SA/DA/AA/HA, % filtered, time), export as CSV, JSON or Markdown (io/RunReport), saving a
// run's parameters as the JSON `ghostlab filter --params` reads, a bar chart of ghosts and
// other points removed per run, and a one-parameter sweep (the viewer runs it as a job
// when sweepRequested is set, and puts the points in `sweep`) plotted against ghosts and
// other points removed.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/ParameterSweep.h"
#include "core/analysis/RunHistory.h"
#include "ui/panels/PanelContext.h"

namespace ghostlab::ui {

struct RunHistoryPanelState {
  char exportPath[256] = "ghostlab-runs.md";  // .csv, .json or .md
  char paramsPath[256] = "params.json";
  std::uint64_t selectedRun = 0;
  // The sweep.
  std::string sweepFilter = "frequency";
  std::string sweepKey = "k";
  float sweepFrom = 0.0f, sweepTo = 2.0f;
  int sweepCount = 9;
  std::vector<SweepPoint> sweep;  // the last sweep's result
  std::string message;            // the last export's outcome or error
};

struct RunHistoryEvents {
  bool sweepRequested = false;             // run sweepParameter(sweepFilter, sweepKey, values) as a job
  std::optional<std::uint64_t> rerun;      // re-run this run's parameters
};

RunHistoryEvents drawRunHistoryPanel(PanelContext& ctx, RunHistory& history, RunHistoryPanelState& ps);

/// The values of the sweep the state asks for.
std::vector<double> sweepValues(const RunHistoryPanelState& ps);

}  // namespace ghostlab::ui
