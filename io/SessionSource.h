#pragma once
// The one place a command turns its SESSION argument into a Session:
//   sim:NAME[:SEED]  - simulate the named scenario in memory (seed 1 when not given)
//   anything else    - a path io::openPath accepts (session dir, KTH folder, .pcd, .ply)
#include <string>

#include "core/Progress.h"
#include "core/model/Session.h"

namespace ghostlab::io {

/// Throws std::runtime_error naming the argument for a bad seed, an unknown scenario or
/// whatever openPath refuses.
Session loadSession(const std::string& pathOrSim, Progress* progress = nullptr);

}  // namespace ghostlab::io
