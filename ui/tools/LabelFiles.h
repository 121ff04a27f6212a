#pragma once
// Where the window keeps a source's hand labels, and their saving. A session directory
// keeps them inside (labels/hand.label, named in manifest.json); any other source (a PCD,
// a PLY, a benchmark folder, a simulated team) beside it as <source>.hand.label, a
// simulated team's under the scratch directory. Writes are atomic (temporary file, then
// rename), so an interrupted save leaves the previous labels intact.
#include <filesystem>
#include <optional>
#include <string>

#include "core/model/LabelClasses.h"
#include "core/model/Labels.h"
#include "core/model/Session.h"

namespace ghostlab::ui {

struct LabelPaths {
  std::filesystem::path home;   // the session path the recovery file is named after
  std::filesystem::path saved;  // the saved hand labels
  bool sessionDirectory = false;
};

/// `scratchDir` holds the labels of sources that are no file ("sim:NAME[:SEED]"); with an
/// empty one such sources have no paths (home and saved empty).
LabelPaths labelPathsFor(const std::string& source, const std::filesystem::path& scratchDir);

/// Saves `labels` (one per point of `session`) atomically; a session directory's manifest
/// is rewritten (atomically) to name labels/hand.label when it did not. Throws
/// std::runtime_error naming the file when it cannot write.
void saveHandLabels(const LabelPaths& paths, const LabelLayer& labels, const LabelClasses& classes);

/// The saved labels of a source that is no session directory (the reader of a session
/// directory loads its own), or nothing when there are none. Throws std::runtime_error
/// naming the file for labels of another point count.
std::optional<LabelLayer> readSavedLabels(const LabelPaths& paths, std::size_t points, const LabelClasses& classes);

}  // namespace ghostlab::ui
