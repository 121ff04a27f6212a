#include "core/labels/LabelChange.h"

#include <stdexcept>

namespace ghostlab::labels {

void LabelChange::record(std::uint32_t i, LabelCode before, LabelCode after) {
  if (std::int64_t(i) <= last_)
    throw std::invalid_argument("label change: point " + std::to_string(i) + " recorded after point " +
                                std::to_string(last_) + " (indices must ascend)");
  last_ = i;
  if (before == after) return;
  ++points_;
  if (!runs_.empty()) {
    LabelRun& r = runs_.back();
    if (r.first + r.count == i && r.before == before && r.after == after) {
      ++r.count;
      return;
    }
  }
  runs_.push_back({i, 1, before, after});
}

std::size_t LabelChange::memoryBytes() const {
  return sizeof(LabelChange) + runs_.capacity() * sizeof(LabelRun) + description_.capacity();
}

void LabelChange::write(LabelLayer& layer, bool forward) const {
  const std::size_t n = layer.codes.size();
  for (const LabelRun& r : runs_) {
    if (std::size_t(r.first) + r.count > n)
      throw std::logic_error("label change \"" + description_ + "\" reaches point " +
                             std::to_string(std::size_t(r.first) + r.count - 1) + " of a layer of " +
                             std::to_string(n));
    const LabelCode expect = forward ? r.before : r.after;
    for (std::uint32_t k = 0; k < r.count; ++k)
      if (layer.codes[r.first + k] != expect)
        throw std::logic_error("label change \"" + description_ + "\": point " + std::to_string(r.first + k) +
                               " does not hold the code the history expects");
  }
  for (const LabelRun& r : runs_) {
    const LabelCode to = forward ? r.after : r.before;
    std::fill_n(layer.codes.begin() + r.first, r.count, to);
  }
}

void LabelChange::apply(LabelLayer& layer) const { write(layer, true); }
void LabelChange::revert(LabelLayer& layer) const { write(layer, false); }

}  // namespace ghostlab::labels
