#pragma once
// Label edits built from a selection or a target layer, ready for EditHistory::apply.
#include <string>

#include "core/labels/LabelChange.h"
#include "core/model/Labels.h"
#include "core/select/Selection.h"

namespace ghostlab::labels {

/// "unknown", "static", "ghost of robot N", "sensor noise": the built-in classes' names.
std::string labelName(LabelCode code);

/// The change that gives every selected point `code` ("label 120 points static").
/// Throws std::invalid_argument when the selection and the layer differ in size.
LabelChange assignLabel(const LabelLayer& layer, const select::Selection& selection, LabelCode code);

/// The change that turns `current` into `target` point by point (an import, a recovered
/// autosave, confirmed proposals). Throws std::invalid_argument on a size difference.
LabelChange changeTo(const LabelLayer& current, const LabelLayer& target, std::string description);

}  // namespace ghostlab::labels
