#include "core/labels/LabelAssignment.h"

#include <stdexcept>

#include "core/model/LabelClasses.h"

namespace ghostlab::labels {

std::string labelName(LabelCode code) { return LabelClasses::builtIn().nameOf(code); }

LabelChange assignLabel(const LabelLayer& layer, const select::Selection& selection, LabelCode code) {
  if (selection.size() != layer.size())
    throw std::invalid_argument("selection of " + std::to_string(selection.size()) +
                                " points for a label layer of " + std::to_string(layer.size()));
  LabelChange change;
  const auto& bits = selection.bits();
  for (std::size_t i = 0; i < bits.size(); ++i)
    if (bits[i]) change.record(std::uint32_t(i), layer.codes[i], code);
  change.setDescription("label " + std::to_string(change.pointCount()) + " points " + labelName(code));
  return change;
}

LabelChange changeTo(const LabelLayer& current, const LabelLayer& target, std::string description) {
  if (current.size() != target.size())
    throw std::invalid_argument("label layer of " + std::to_string(target.size()) +
                                " points replaces one of " + std::to_string(current.size()));
  LabelChange change(std::move(description));
  for (std::size_t i = 0; i < current.size(); ++i)
    if (current.codes[i] != target.codes[i]) change.record(std::uint32_t(i), current.codes[i], target.codes[i]);
  return change;
}

}  // namespace ghostlab::labels
