#pragma once
// Reads the vertices of a PLY file (ascii or binary) into a PointTable through PCL's
// pcl::PLYReader (red/green/blue[/alpha] arrive packed as PCL's rgb/rgba field).
#include <filesystem>

#include "io/PointTable.h"

namespace ghostlab::io {

/// Throws std::runtime_error "<file>: <problem>" for a missing, truncated or malformed file.
PointTable readPly(const std::filesystem::path& file);

}  // namespace ghostlab::io
