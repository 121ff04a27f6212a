#pragma once
// Export and import of a label layer: a PCD with a `label` field (the points' x y z and
// their label code, one record per point in cloud order), or a SemanticKITTI-style `.label`
// file (io/LabelFile.h). Imports refuse labels of another point count than the session's.
#include <cstddef>
#include <filesystem>

#include "core/model/FusedCloud.h"
#include "core/model/Labels.h"

namespace ghostlab::io {

enum class LabelFileFormat { Pcd, SemanticKitti };

/// By extension: ".pcd" or ".label" (any case). Throws std::runtime_error naming the file
/// for any other.
LabelFileFormat labelFormatOf(const std::filesystem::path& file);

/// Writes a binary PCD with fields x y z (float) and label (uint32, the label code),
/// atomically. Throws std::invalid_argument when the layer and the cloud differ in size,
/// std::runtime_error naming the file when it cannot be written.
void exportLabelsPcd(const std::filesystem::path& file, const FusedCloud& cloud, const LabelLayer& labels);

/// The `label` field of a PCD as label codes. The field may be any integer type (or a
/// float holding whole numbers); SemanticKITTI's instance bits (above the low 16) are
/// ignored. Throws std::runtime_error naming the file for: no `label` field, a point count
/// other than expectedPoints, a value that is no label code (not 0..255).
LabelLayer importLabelsPcd(const std::filesystem::path& file, std::size_t expectedPoints);

/// Either format, chosen by extension.
void exportLabels(const std::filesystem::path& file, const FusedCloud& cloud, const LabelLayer& labels);
LabelLayer importLabels(const std::filesystem::path& file, std::size_t expectedPoints);

}  // namespace ghostlab::io
