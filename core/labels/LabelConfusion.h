#pragma once
// Agreement between two label layers over the same points, typically hand labels against
// the simulator's truth (the Metrics panel; `ghostlab eval --labels hand`): the count of
// every (reference code, label code) pair, and a summary by class.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/model/Labels.h"

namespace ghostlab::labels {

/// Counts by coarse class. "Ghost" is any ghost code, whatever robot it names.
struct ConfusionSummary {
  std::uint64_t ghostAsGhost = 0;     // reference ghost, labeled ghost (any robot)
  std::uint64_t ghostAsStatic = 0;    // reference ghost, labeled static
  std::uint64_t staticAsGhost = 0;    // reference static, labeled ghost
  std::uint64_t staticAsStatic = 0;
  std::uint64_t unlabeled = 0;        // labeled unknown (reference known)
  std::uint64_t referenceUnknown = 0; // reference unknown (not compared)
  std::uint64_t wrongRobot = 0;       // of ghostAsGhost: the label names another robot

  /// Points both layers label (known in each).
  std::uint64_t compared() const { return ghostAsGhost + ghostAsStatic + staticAsGhost + staticAsStatic; }
  /// Fraction of compared points on which the classes (static / ghost) agree; 0 if none.
  double agreement() const;
  /// Cohen's kappa of the static / ghost decision over the compared points (0 if none).
  double kappa() const;
};

class LabelConfusion {
 public:
  /// Throws std::invalid_argument when the layers differ in size.
  LabelConfusion(const LabelLayer& reference, const LabelLayer& labels);

  std::size_t points() const { return points_; }
  std::uint64_t count(LabelCode reference, LabelCode label) const {
    return counts_[std::size_t(reference) * 256 + label];
  }
  /// Codes that occur in either layer, ascending (the rows and columns worth showing).
  const std::vector<LabelCode>& codes() const { return codes_; }
  ConfusionSummary summary() const;

 private:
  std::vector<std::uint64_t> counts_;  // 256 x 256, [reference][label]
  std::vector<LabelCode> codes_;
  std::size_t points_ = 0;
};

}  // namespace ghostlab::labels
