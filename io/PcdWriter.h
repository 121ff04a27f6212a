#pragma once
// Writes a PointTable as a binary PCD file (little-endian records, VIEWPOINT from the
// table's viewpoint).
#include <filesystem>

#include "io/PointTable.h"

namespace ghostlab::io {

/// Plain write (callers that need atomicity write inside an AtomicDirectory, or use
/// writeBinaryPcdAtomically). Throws std::runtime_error naming the file on failure.
void writeBinaryPcd(const std::filesystem::path& file, const PointTable& table);
/// Same, through an AtomicFile (temporary file, fsync, rename).
void writeBinaryPcdAtomically(const std::filesystem::path& file, const PointTable& table);

}  // namespace ghostlab::io
