#pragma once
// GHOSTLAB_THREADS=n: at most n threads in TBB's parallel loops (tbb::parallel_for and the
// like) for the life of the process. GhostLab's own std::threads (jobs, live ingest,
// continuous filtering, the session replica, autosave) are not counted and keep running.
// The TSan test preset sets it to 1: Debian's libtbb is not built with TSan, which therefore
// cannot see the scheduler's synchronisation and reports races inside its headers; with one
// thread in TBB every report left is about GhostLab's own threads.
#include <memory>

#include <tbb/global_control.h>

namespace ghostlab {

/// What GHOSTLAB_THREADS asks for: 0 when it is unset or empty (no limit), the number when it
/// is a whole number from 1 to 4096. Anything else throws std::invalid_argument with a
/// message naming the variable and its value.
int threadLimitFromEnvironment();

/// TBB held to `threads` threads while the returned object lives; none (no limit) for 0.
std::unique_ptr<tbb::global_control> limitThreads(int threads);

}  // namespace ghostlab
