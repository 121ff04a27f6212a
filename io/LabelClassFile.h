#pragma once
// Class files (io/FORMATS.md, "Label class file"): the label classes of a session as JSON,
// each with its name, role, SemanticKITTI-compatible id, colour and key. The built-in set
// is assets/labels/classes.json.
#include <filesystem>
#include <string_view>

#include "core/model/LabelClasses.h"

namespace ghostlab::io {

/// Parses a class file's text. Throws std::runtime_error with one line naming `file` and
/// the class: not JSON, a missing or mistyped member, a duplicate id or key, no colour, ...
LabelClasses parseLabelClasses(std::string_view text, const std::filesystem::path& file);
/// Reads and parses a class file; a file that cannot be read is refused the same way.
LabelClasses readLabelClasses(const std::filesystem::path& file);

}  // namespace ghostlab::io
