#pragma once
// The sidecar of a label file: <file>.json beside `hand.label` or `labels.pcd` (io/FORMATS.md,
// "Label sidecar"). It records who made the labels and when (labels::LabelProvenance), and
// for a merged file under review the disputed points and how far the review got
// (labels::ReviewState).
#include <filesystem>
#include <optional>
#include <string_view>

#include "core/labels/LabelProvenance.h"
#include "core/labels/ReviewState.h"
#include "core/model/LabelClasses.h"

namespace ghostlab::io {

struct LabelSidecar {
  labels::LabelProvenance provenance;
  std::optional<labels::ReviewState> review;
  bool operator==(const LabelSidecar&) const = default;
};

/// <labelFile>.json
std::filesystem::path sidecarOf(const std::filesystem::path& labelFile);

/// The sidecar as JSON text, and back; a review's labels are written as the ids of
/// `classes` (an id of no class reads back as unknown). Parsing throws std::runtime_error
/// with one line naming `file` and the key for a malformed sidecar.
std::string formatLabelSidecar(const LabelSidecar& sidecar, const LabelClasses& classes = LabelClasses::builtIn());
LabelSidecar parseLabelSidecar(std::string_view text, const std::filesystem::path& file,
                               const LabelClasses& classes = LabelClasses::builtIn());

/// Writes sidecarOf(labelFile) atomically.
void writeLabelSidecar(const std::filesystem::path& labelFile, const LabelSidecar& sidecar,
                       const LabelClasses& classes = LabelClasses::builtIn());
/// Reads sidecarOf(labelFile); none when there is no such file.
std::optional<LabelSidecar> readLabelSidecar(const std::filesystem::path& labelFile,
                                             const LabelClasses& classes = LabelClasses::builtIn());

/// "2026-12-20T23:40:05Z" for Unix seconds, and back (false for another form).
std::string isoTime(std::int64_t unixSeconds);
bool parseIsoTime(const std::string& text, std::int64_t& unixSeconds);

}  // namespace ghostlab::io
