#pragma once
// A sweep of one filter parameter (for instance k of the frequency filter) against the
// ghosts and other points removed: the filter is run once per value on the same session
// and each mask is counted against the truth layer.
#include <functional>
#include <string>
#include <vector>

#include "core/Progress.h"
#include "core/filters/Filter.h"
#include "core/metrics/GhostCounts.h"

namespace ghostlab {

struct SweepPoint {
  double value = 0;
  GhostCounts counts;
  double seconds = 0;
};

using ParameterSetter = std::function<void(Filter&, double)>;

/// Sets the parameter named by its JSON key (io/FilterParams: snake_case field names) on a
/// filter of the same kind: frequency (resolution, k), visibility (resolution, gap, depth,
/// min_count), position (k, sigma), direction (half_angle_deg, beyond), body (k, margin,
/// floor_gap), occupancy (resolution, hit, miss, threshold, clearance), vfa's colour fit
/// (colour_fit.k) and spotlight construction (spotlight_construction.distant_fraction,
/// .thickness, .slice_angle_deg, .padding). Throws std::invalid_argument naming the filter
/// and the key otherwise.
ParameterSetter parameterSetter(const Filter& filter, const std::string& key);

/// count values from `from` to `to` inclusive, evenly spaced (count >= 2, or 1 for `from`).
std::vector<double> evenlySpaced(double from, double to, int count);

/// Runs a copy of `base` with the parameter at each value; progress from 0 to 1 over the
/// values (a cancel throws Cancelled between runs or inside one).
std::vector<SweepPoint> sweepParameter(const Session& session, const Filter& base, const std::string& key,
                                       const std::vector<double>& values, const LabelLayer& truth,
                                       Progress* progress = nullptr);

}  // namespace ghostlab
