#pragma once
// Turns a PointTable (any field layout a PCD, PLY or PointCloud2 carries) into a frame's
// points: x y z of any numeric type; colour from a packed rgb/rgba field (float-packed or
// uint32, 0x00RRGGBB / 0xAARRGGBB) or from separate r g b / red green blue bytes;
// intensity from an `intensity` field; a `label` field kept aside. Points with a
// non-finite coordinate (the NaN pixels of an organized depth image) are dropped and
// counted.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/model/PointBuffer.h"
#include "io/PointTable.h"

namespace ghostlab::io {

struct DecodedPoints {
  PointBuffer points;
  std::size_t droppedInvalid = 0;
  std::vector<std::uint32_t> labels;  // from a `label` field, one per kept point; else empty
};

/// Throws std::runtime_error "<file>: <problem>" when x, y or z is missing. A table whose
/// points are all invalid decodes to an empty buffer (callers decide if that is an error).
DecodedPoints decodePoints(const PointTable& table, const std::filesystem::path& file);

}  // namespace ghostlab::io
