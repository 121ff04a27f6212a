#pragma once
// Where GhostLab's assets/ folder is: $GHOSTLAB_ASSETS, then next to the executable's
// install prefix (share/ghostlab/assets), then the source tree it was built from; and the
// folder of the running program, where its sibling programs are.
#include <filesystem>

namespace ghostlab::io {

/// The folder of the running program (/proc/self/exe); throws std::runtime_error if it
/// cannot be read.
std::filesystem::path programFolder();

std::filesystem::path assetsDir();
/// assets/<relative>; throws std::runtime_error naming the path when it does not exist.
std::filesystem::path assetPath(const std::filesystem::path& relative);

}  // namespace ghostlab::io
