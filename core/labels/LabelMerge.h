#pragma once
// One label layer from several labelers' (ghostlab labels merge). A labeler who left a
// point unknown abstains there: a point whose known labels all agree takes that label (none
// known: unknown). The others are disputed, and the policy decides them:
//   majority  the label most labelers gave; a tie stays unknown (undecided)
//   a-wins    the first layer's label where it has one, else the next layer's, ...
//   review    left unknown, each disputed point kept with every labeler's label in a
//             ReviewState for the review mode to settle
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/labels/ReviewState.h"
#include "core/model/Labels.h"

namespace ghostlab::labels {

enum class MergePolicy { Majority, AWins, Review };
const char* toString(MergePolicy p);
/// "majority", "a-wins", "review"; false for another word.
bool parseMergePolicy(const std::string& text, MergePolicy& out);

struct MergeResult {
  LabelLayer merged;
  std::uint64_t agreed = 0;     // points whose known labels agree (or none is known)
  std::uint64_t disputed = 0;   // the others
  std::uint64_t decided = 0;    // disputed points the policy gave a label
  std::optional<ReviewState> review;  // the review policy's
};

/// Merges two or more layers of one size (std::invalid_argument otherwise); `sources` names
/// them for the review state (one per layer).
MergeResult mergeLabels(const std::vector<const LabelLayer*>& layers, MergePolicy policy,
                        const std::vector<std::string>& sources);

}  // namespace ghostlab::labels
