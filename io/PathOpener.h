#pragma once
// Opens whatever a user points GhostLab at: a session directory (manifest.json), a KTH
// DynamicMap folder (pcd/), a .pcd or a .ply file.
#include <filesystem>
#include <memory>

#include "core/Progress.h"
#include "core/model/Session.h"
#include "io/FrameSource.h"

namespace ghostlab::io {

/// The source for `path`. Throws std::runtime_error "<path>: <problem>" for a missing path,
/// a directory that is neither a session nor a KTH folder, an unknown file type, and
/// whatever the chosen reader refuses (a bad manifest, a truncated PCD, ...).
std::unique_ptr<FrameSource> openSource(const std::filesystem::path& path);

/// The whole session at `path` (openSource + readAll).
Session openPath(const std::filesystem::path& path, Progress* progress = nullptr);

}  // namespace ghostlab::io
