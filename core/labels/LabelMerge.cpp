#include "core/labels/LabelMerge.h"

#include <array>
#include <stdexcept>

namespace ghostlab::labels {

const char* toString(MergePolicy p) {
  switch (p) {
    case MergePolicy::Majority: return "majority";
    case MergePolicy::AWins: return "a-wins";
    case MergePolicy::Review: return "review";
  }
  return "?";
}

bool parseMergePolicy(const std::string& text, MergePolicy& out) {
  for (MergePolicy p : {MergePolicy::Majority, MergePolicy::AWins, MergePolicy::Review})
    if (text == toString(p)) {
      out = p;
      return true;
    }
  return false;
}

MergeResult mergeLabels(const std::vector<const LabelLayer*>& layers, MergePolicy policy,
                        const std::vector<std::string>& sources) {
  if (layers.size() < 2) throw std::invalid_argument("a merge needs two or more label layers");
  if (sources.size() != layers.size()) throw std::invalid_argument("a merge needs one source name per layer");
  const std::size_t n = layers[0]->size();
  for (const LabelLayer* l : layers)
    if (l->size() != n)
      throw std::invalid_argument("label layers of " + std::to_string(n) + " and " + std::to_string(l->size()) +
                                  " points");
  MergeResult out;
  out.merged.codes.assign(n, label::kUnknown);
  if (policy == MergePolicy::Review) {
    out.review.emplace();
    out.review->sources = sources;
    out.review->labels.resize(layers.size());
  }
  std::array<std::uint32_t, 256> votes{};
  std::vector<LabelCode> used;
  for (std::size_t i = 0; i < n; ++i) {
    used.clear();
    LabelCode first = label::kUnknown;
    for (const LabelLayer* l : layers) {
      const LabelCode c = l->codes[i];
      if (c == label::kUnknown) continue;
      if (used.empty()) first = c;
      if (votes[c]++ == 0) used.push_back(c);
    }
    if (used.size() <= 1) {
      ++out.agreed;
      out.merged.codes[i] = first;
    } else {
      ++out.disputed;
      switch (policy) {
        case MergePolicy::Majority: {
          LabelCode best = label::kUnknown;
          std::uint32_t most = 0;
          bool tie = false;
          for (LabelCode c : used) {
            if (votes[c] > most) most = votes[c], best = c, tie = false;
            else if (votes[c] == most) tie = true;
          }
          if (!tie) {
            out.merged.codes[i] = best;
            ++out.decided;
          }
          break;
        }
        case MergePolicy::AWins:
          out.merged.codes[i] = first;
          ++out.decided;
          break;
        case MergePolicy::Review:
          out.review->points.push_back(std::uint32_t(i));
          for (std::size_t s = 0; s < layers.size(); ++s) out.review->labels[s].push_back(layers[s]->codes[i]);
          out.review->settled.push_back(0);
          break;
      }
    }
    for (LabelCode c : used) votes[c] = 0;
  }
  return out;
}

}  // namespace ghostlab::labels
