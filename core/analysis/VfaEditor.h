#pragma once
// The VFA editors' state as one value: the spotlight and colour-block sets being edited, the
// construction parameters of the automatic sets, and whether each set is automatic or the
// edited one. filter() is the VfaFilter the state means; it saves as the parameter JSON
// `ghostlab filter --params` reads (io/FilterParamsWriter), so a GUI-tuned VFA re-runs
// headless with the same mask.
#include "core/analysis/ColourBlockSet.h"
#include "core/analysis/SpotlightSet.h"
#include "core/filters/VfaFilter.h"

namespace ghostlab {

struct VfaEditor {
  bool autoSpotlights = true;
  SpotlightSet spotlights;
  SpotlightParams construction;
  bool autoColourBlocks = true;
  ColourBlockSet colourBlocks;
  ColourBlockParams colourFit;

  static VfaEditor fromParams(const VfaParams& p);
  VfaParams params() const;
  VfaFilter filter() const { return VfaFilter(params()); }
  /// Switches the spotlights to explicit, starting from the automatic construction on the
  /// session (what the analyst then edits).
  void takeAutomaticSpotlights(const Session& session, const Mask* active = nullptr);
  /// Same for the colour blocks, from the robots' colours.
  void takeAutomaticColourBlocks(const Session& session);
};

}  // namespace ghostlab
