#pragma once
// Data the benchmarks share: lap-stereo-large simulated once (seed 1), and the thread
// count control every benchmark's Arg(threads) sets.
#include <memory>

#include <tbb/global_control.h>

#include "core/model/Session.h"

namespace ghostlab::bench {

/// lap-stereo-large, simulated on first use (about 2.3 M points).
const Session& stereoLarge();

/// lap-stereo-large with `factor` times the stereo rays across and down (factor^2 times the
/// points: 2 -> about 9.2 M, 4 -> about 36.7 M), simulated on first use and kept. Factor 1
/// is stereoLarge().
const Session& stereoLargeScaled(int factor);
/// The same session, shared (for a Viewer to show; factor 1 is a copy of stereoLarge()).
std::shared_ptr<Session> stereoLargeScaledShared(int factor);

/// Caps TBB at n threads for the lifetime of the object.
inline std::unique_ptr<tbb::global_control> threads(int n) {
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::size_t(n));
}

}  // namespace ghostlab::bench
