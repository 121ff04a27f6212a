#include "core/labels/LabelConfusion.h"

#include <stdexcept>
#include <string>

namespace ghostlab::labels {

double ConfusionSummary::agreement() const {
  const double n = double(compared());
  return n > 0 ? double(ghostAsGhost + staticAsStatic) / n : 0.0;
}

double ConfusionSummary::kappa() const {
  const double n = double(compared());
  if (n <= 0) return 0.0;
  const double po = double(ghostAsGhost + staticAsStatic) / n;
  const double refGhost = double(ghostAsGhost + ghostAsStatic) / n;
  const double labGhost = double(ghostAsGhost + staticAsGhost) / n;
  const double pe = refGhost * labGhost + (1 - refGhost) * (1 - labGhost);
  return pe < 1.0 ? (po - pe) / (1.0 - pe) : (po == 1.0 ? 1.0 : 0.0);
}

LabelConfusion::LabelConfusion(const LabelLayer& reference, const LabelLayer& labels)
    : counts_(256 * 256, 0), points_(reference.size()) {
  if (reference.size() != labels.size())
    throw std::invalid_argument("confusion: reference of " + std::to_string(reference.size()) +
                                " labels against " + std::to_string(labels.size()));
  for (std::size_t i = 0; i < reference.size(); ++i)
    ++counts_[std::size_t(reference.codes[i]) * 256 + labels.codes[i]];
  std::vector<bool> seen(256, false);
  for (std::size_t r = 0; r < 256; ++r)
    for (std::size_t l = 0; l < 256; ++l)
      if (counts_[r * 256 + l]) seen[r] = seen[l] = true;
  for (std::size_t c = 0; c < 256; ++c)
    if (seen[c]) codes_.push_back(LabelCode(c));
}

ConfusionSummary LabelConfusion::summary() const {
  ConfusionSummary s;
  for (LabelCode r : codes_)
    for (LabelCode l : codes_) {
      const std::uint64_t n = count(r, l);
      if (!n) continue;
      if (!label::isKnown(r)) s.referenceUnknown += n;
      else if (!label::isKnown(l)) s.unlabeled += n;
      else if (label::isGhost(r) && label::isGhost(l)) {
        s.ghostAsGhost += n;
        if (r != l) s.wrongRobot += n;
      } else if (label::isGhost(r)) s.ghostAsStatic += n;
      else if (label::isGhost(l)) s.staticAsGhost += n;
      else s.staticAsStatic += n;
    }
  return s;
}

}  // namespace ghostlab::labels
