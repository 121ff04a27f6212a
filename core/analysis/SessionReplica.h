#pragma once
// The map server's own copy of a growing session: the frames the shown session has beyond
// the replica are copied into it (metadata with the poses as fused, sensor-frame points,
// colour, intensity, truth), so a background run reads the replica while the shown session
// keeps growing on the UI thread. The copy is exact: the same sensor poses register the
// same world points, in the same order.
#include <cstddef>
#include <cstdint>

#include "core/model/Session.h"

namespace ghostlab {

/// Appends the frames of `from` that `to` lacks (to must be a prefix copy of from: an empty
/// session or an earlier replica) and takes its robots and room; at most up to frame
/// `upToFrames` (exclusive). Returns frames copied.
std::size_t catchUpReplica(const Session& from, Session& to, std::size_t upToFrames = SIZE_MAX);

}  // namespace ghostlab
