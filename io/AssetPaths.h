#pragma once
// Where GhostLab's assets/ folder is: $GHOSTLAB_ASSETS, then next to the executable's
// install prefix (share/ghostlab/assets), then the source tree it was built from.
#include <filesystem>

namespace ghostlab::io {

std::filesystem::path assetsDir();
/// assets/<relative>; throws std::runtime_error naming the path when it does not exist.
std::filesystem::path assetPath(const std::filesystem::path& relative);

}  // namespace ghostlab::io
