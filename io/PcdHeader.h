#pragma once
// The text header of a PCD file (PCL's format, v0.7), parsed and checked strictly so that
// a truncated or malformed file is refused with one line naming the file and the problem
// before any PCL code sees it (PCL crashes on some such files, e.g. an empty one).
#include <Eigen/Geometry>
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "io/PointTable.h"

namespace ghostlab::io {

enum class PcdEncoding { Ascii, Binary, BinaryCompressed };

struct PcdHeader {
  std::vector<PointField> fields;  // offsets as packed in a binary record
  std::uint32_t width = 0, height = 1;
  std::size_t points = 0;
  std::uint32_t pointStep = 0;
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();
  PcdEncoding encoding = PcdEncoding::Binary;
  std::size_t dataOffset = 0;  // byte offset of the body in the file
};

/// Reads and checks the header, and checks that the body is as long as the header says
/// (binary: points * pointStep bytes; binary_compressed: the size words and the compressed
/// block; ascii: at least `points` data lines, each value one its field's type holds, a bad
/// one named by line and column). Throws std::runtime_error "<file>: <problem>".
PcdHeader readPcdHeader(const std::filesystem::path& file);

/// The header text for a table written with the given encoding (ends with the DATA line).
std::string formatPcdHeader(const PointTable& table, PcdEncoding encoding);

}  // namespace ghostlab::io
