#pragma once
// SemanticKITTI-style `.label` files: one little-endian uint32 per point, in cloud order.
// GhostLab writes its label code (0 unknown, 1 static, 2 + r ghost of robot r) in the low
// 16 bits (SemanticKITTI's semantic class) and 0 in the high 16 bits (the instance id).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/model/Labels.h"

namespace ghostlab::io {

/// Raw uint32 values of a .label file. Throws std::runtime_error naming the file when it
/// cannot be read or its size is not a whole number of uint32 values.
std::vector<std::uint32_t> readLabelValues(const std::filesystem::path& file);
/// Writes raw values atomically (temporary file + rename).
void writeLabelValues(const std::filesystem::path& file, const std::vector<std::uint32_t>& values);

/// A label layer from a .label file of a session with `expectedPoints` points. Refuses
/// (std::runtime_error naming the file) a count that differs from expectedPoints and a
/// semantic value that is no GhostLab label code (> 255); the instance bits are ignored.
LabelLayer readLabelFile(const std::filesystem::path& file, std::size_t expectedPoints);
/// Writes a label layer atomically, one uint32 per point (code in the low 16 bits).
void writeLabelFile(const std::filesystem::path& file, const LabelLayer& labels);

}  // namespace ghostlab::io
