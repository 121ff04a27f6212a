#pragma once
// The PointCloud2 layout GhostLab exports a frame in (ROS 1 bags and ROS 2 logs alike):
// x y z float32 (sensor frame) at 0, rgb float32 (packed 0x00RRGGBB) at 12, intensity float32
// at 16, and with ground truth a uint8 "label" (the truth code) at 20; 24 bytes a point with
// the label, 20 without. Plain C++.
#include <cstddef>
#include <cstdint>

#include "core/model/Session.h"

namespace ghostlab::io {

inline std::uint32_t framePointStep(bool labels) { return labels ? 24 : 20; }

/// Writes frame `f`'s points in that layout into `out` (f.count * framePointStep(labels)
/// bytes, zeroed by the caller: the padding stays 0).
void packFramePoints(const Session& session, const Frame& f, bool labels, std::uint8_t* out);

}  // namespace ghostlab::io
