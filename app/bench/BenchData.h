#pragma once
// Data the benchmarks share: lap-stereo-large simulated once (seed 1), and the thread
// count control every benchmark's Arg(threads) sets.
#include <memory>

#include <tbb/global_control.h>

#include "core/model/Session.h"

namespace ghostlab::bench {

/// lap-stereo-large, simulated on first use (about 2.3 M points).
const Session& stereoLarge();

/// Caps TBB at n threads for the lifetime of the object.
inline std::unique_ptr<tbb::global_control> threads(int n) {
  return std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, std::size_t(n));
}

}  // namespace ghostlab::bench
