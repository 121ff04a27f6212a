#pragma once
// Writes a session as a session directory (io/FORMATS.md): manifest.json, one binary PCD
// per frame in the sensor frame (frames/NNNNNN.pcd, fields x y z rgb intensity, the sensor
// pose in VIEWPOINT) and the label layers beside them (labels/truth.label,
// labels/hand.label). The directory is built under a temporary name and swapped in whole,
// so an existing session at that path is replaced only by a complete one.
#include <filesystem>

#include "core/Progress.h"
#include "core/model/Session.h"

namespace ghostlab::io {

void writeSession(const Session& session, const std::filesystem::path& dir, Progress* progress = nullptr);

}  // namespace ghostlab::io
