#pragma once
// SemanticKITTI-style `.label` files: one little-endian uint32 per point, in cloud order.
// GhostLab writes each point's class id (core/model/LabelClasses.h; built in: 0 unknown,
// 1 static, 2 + r ghost of robot r, 254 dynamic, 255 sensor noise) in the low 16 bits
// (SemanticKITTI's semantic class) and 0 in the high 16 bits (the instance id). A value
// whose id is no class is kept as it was (LabelLayer::foreign) and read as unknown.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/model/LabelClasses.h"
#include "core/model/Labels.h"

namespace ghostlab::io {

/// Raw uint32 values of a .label file. Throws std::runtime_error naming the file when it
/// cannot be read or its size is not a whole number of uint32 values.
std::vector<std::uint32_t> readLabelValues(const std::filesystem::path& file);
/// Writes raw values atomically (temporary file + rename).
void writeLabelValues(const std::filesystem::path& file, const std::vector<std::uint32_t>& values);

/// A label layer from a .label file of a session with `expectedPoints` points. Refuses
/// (std::runtime_error naming the file) a count that differs from expectedPoints. The
/// instance bits are ignored; a value whose semantic id is no class of `classes` reads as
/// unknown and is kept whole in LabelLayer::foreign.
LabelLayer readLabelFile(const std::filesystem::path& file, std::size_t expectedPoints,
                         const LabelClasses& classes = LabelClasses::builtIn());
/// Writes a label layer atomically, one uint32 per point (its class id in the low 16 bits;
/// a foreign point still unknown: its value as read). Throws std::invalid_argument for a
/// code that is no class of `classes`.
void writeLabelFile(const std::filesystem::path& file, const LabelLayer& labels,
                    const LabelClasses& classes = LabelClasses::builtIn());

/// The values a layer is written as, by the rules of writeLabelFile.
std::vector<std::uint32_t> labelValuesOf(const LabelLayer& labels, const LabelClasses& classes);
/// The layer `values` read as, by the rules of readLabelFile.
LabelLayer labelLayerOf(const std::vector<std::uint32_t>& values, const LabelClasses& classes);

/// One line for a layer read with foreign values, naming the ids the class file lacks:
/// "<file>: class id 40 (12 points), 44 (3 points) is in no class of the class file: shown as
/// unknown, written back unchanged"; empty when there are none.
std::string foreignLabelNote(const std::filesystem::path& file, const LabelLayer& labels);

}  // namespace ghostlab::io
