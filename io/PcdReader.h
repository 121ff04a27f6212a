#pragma once
// Reads a PCD file (ascii, binary or binary_compressed) into a PointTable: the header is
// checked first (PcdHeader), then PCL's pcl::PCDReader reads the body.
#include <filesystem>

#include "io/PointTable.h"

namespace ghostlab::io {

/// Throws std::runtime_error "<file>: <problem>" for a missing, truncated or malformed file.
PointTable readPcd(const std::filesystem::path& file);

}  // namespace ghostlab::io
