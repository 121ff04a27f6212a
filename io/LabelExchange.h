#pragma once
// Export and import of a label layer: a PCD with a `label` field (the points' x y z and
// their label code, one record per point in cloud order), or a SemanticKITTI-style `.label`
// file (io/LabelFile.h). Imports refuse labels of another point count than the session's.
#include <cstddef>
#include <filesystem>

#include "core/model/FusedCloud.h"
#include "core/model/LabelClasses.h"
#include "core/model/Labels.h"

namespace ghostlab::io {

enum class LabelFileFormat { Pcd, SemanticKitti };

/// By extension: ".pcd" or ".label" (any case). Throws std::runtime_error naming the file
/// for any other.
LabelFileFormat labelFormatOf(const std::filesystem::path& file);

/// Writes a binary PCD with fields x y z (float) and label (uint32, the class id of
/// `classes`, or a foreign point's value as read), atomically. Throws std::invalid_argument
/// when the layer and the cloud differ in size, std::runtime_error naming the file when it
/// cannot be written.
void exportLabelsPcd(const std::filesystem::path& file, const FusedCloud& cloud, const LabelLayer& labels,
                     const LabelClasses& classes = LabelClasses::builtIn());

/// The `label` field of a PCD as label codes of `classes`. The field may be any integer type
/// (or a float holding whole numbers); SemanticKITTI's instance bits (above the low 16) are
/// ignored; an id that is no class reads as unknown and is kept (LabelLayer::foreign).
/// Throws std::runtime_error naming the file for: no `label` field, a point count other
/// than expectedPoints, a value that is no label (negative, fractional, above 2^32 - 1).
LabelLayer importLabelsPcd(const std::filesystem::path& file, std::size_t expectedPoints,
                           const LabelClasses& classes = LabelClasses::builtIn());

/// The number of labels a file holds (a .label's size / 4, a PCD's header POINTS), for
/// label files compared or merged without their session. Throws std::runtime_error naming
/// the file when it cannot be read.
std::size_t labelCountOf(const std::filesystem::path& file);

/// Either format, chosen by extension.
void exportLabels(const std::filesystem::path& file, const FusedCloud& cloud, const LabelLayer& labels,
                  const LabelClasses& classes = LabelClasses::builtIn());
LabelLayer importLabels(const std::filesystem::path& file, std::size_t expectedPoints,
                        const LabelClasses& classes = LabelClasses::builtIn());

}  // namespace ghostlab::io
