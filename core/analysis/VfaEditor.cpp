#include "core/analysis/VfaEditor.h"

#include "core/filters/ColourBlockBuilder.h"
#include "core/filters/SpotlightBuilder.h"

namespace ghostlab {

VfaEditor VfaEditor::fromParams(const VfaParams& p) {
  VfaEditor e;
  e.autoSpotlights = p.autoSpotlights;
  e.spotlights = SpotlightSet(p.spotlights);
  e.construction = p.spotlight;
  e.autoColourBlocks = p.autoColourBlocks;
  e.colourBlocks = ColourBlockSet(p.colourBlocks);
  e.colourFit = p.colour;
  return e;
}

VfaParams VfaEditor::params() const {
  VfaParams p;
  p.autoSpotlights = autoSpotlights;
  p.spotlights = spotlights.boxes();
  p.spotlight = construction;
  p.autoColourBlocks = autoColourBlocks;
  p.colourBlocks = colourBlocks.blocks();
  p.colour = colourFit;
  return p;
}

void VfaEditor::takeAutomaticSpotlights(const Session& session, const Mask* active) {
  spotlights = SpotlightSet(buildSpotlights(session, construction, active), spotlights.minSize());
  autoSpotlights = false;
}

void VfaEditor::takeAutomaticColourBlocks(const Session& session) {
  colourBlocks = ColourBlockSet(buildColourBlocks(session.robots, colourFit));
  autoColourBlocks = false;
}

}  // namespace ghostlab
