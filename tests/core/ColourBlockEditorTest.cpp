// The colour-block (IBF) editor's model: list edits, fit from selection on known colours,
// the points a block removes, the colour histogram, and an edited block's effect on VFA.
#include <gtest/gtest.h>

#include "core/analysis/ColourBlockSet.h"
#include "core/analysis/ColourHistogram.h"
#include "core/filters/VfaFilter.h"
#include "FilterTestData.h"

using namespace ghostlab;
using Eigen::AlignedBox3f;
using Eigen::Vector3f;

namespace {
// Six points in a row at x = 0..5, with the given colours.
Session row(const std::vector<Rgb8>& colours) {
  std::vector<Vector3f> pts;
  for (std::size_t i = 0; i < colours.size(); ++i) pts.emplace_back(float(i), 0.5f, 0.5f);
  return test::cloudOf(pts, colours);
}
}  // namespace

TEST(ColourBlockEditor, FitFromSelectionIsMeanPlusMinusKSdOfTheSelectedColours) {
  // Points 0-3: (100|120, 50|70, 0): mean (110, 60, 0), SD (10, 10, 0). Points 4, 5 not selected.
  const Session s = row({{100, 50, 0}, {120, 50, 0}, {100, 70, 0}, {120, 70, 0}, {0, 0, 255}, {255, 255, 255}});
  const std::vector<std::uint32_t> sel = {0, 1, 2, 3};
  EXPECT_EQ(fitFromSelection(s.cloud(), sel, 1.0f), (ColourBlock{{100, 50, 0}, {120, 70, 0}}));
  EXPECT_EQ(fitFromSelection(s.cloud(), sel, 2.0f), (ColourBlock{{90, 40, 0}, {130, 80, 0}}));
  // k = 1.5: 110 +- 15.
  EXPECT_EQ(fitFromSelection(s.cloud(), sel, 1.5f), (ColourBlock{{95, 45, 0}, {125, 75, 0}}));
  // A minimum half-width widens the flat blue channel.
  EXPECT_EQ(fitFromSelection(s.cloud(), sel, 1.0f, 12.0f), (ColourBlock{{98, 48, 0}, {122, 72, 12}}));
  // k = 20: 110 +- 200 clamps to the channel's range.
  EXPECT_EQ(fitFromSelection(s.cloud(), sel, 20.0f), (ColourBlock{{0, 0, 0}, {255, 255, 0}}));
  // Mean (50, 50, 50) +- 0.5 * SD 0: an exact colour.
  const Session grey = row({{50, 50, 50}, {50, 50, 50}});
  EXPECT_EQ(fitFromSelection(grey.cloud(), {0, 1}, 0.5f), (ColourBlock{{50, 50, 50}, {50, 50, 50}}));
  EXPECT_THROW(fitFromSelection(s.cloud(), {}, 1.0f), std::invalid_argument);
  EXPECT_THROW(fitFromSelection(s.cloud(), {0, 6}, 1.0f), std::invalid_argument);
  EXPECT_THROW(fitFromSelection(s.cloud(), sel, -1.0f), std::invalid_argument);

  ColourBlockSet set;
  EXPECT_EQ(set.addFitted(s.cloud(), sel, 1.0f), 0u);
  set.refit(0, s.cloud(), sel, 2.0f);  // k adjusted after the fit
  EXPECT_EQ(set.block(0), (ColourBlock{{90, 40, 0}, {130, 80, 0}}));
}

TEST(ColourBlockEditor, EditedBlockChangesTheVfaResultAsComputedByHand) {
  const Session s = row({{200, 30, 30}, {190, 40, 20}, {30, 30, 200}, {128, 128, 128}, {250, 0, 0}, {100, 100, 100}});
  VfaFilter f;
  f.params.autoSpotlights = false;
  f.params.autoColourBlocks = false;
  f.params.spotlights = {AlignedBox3f(Vector3f(-1, 0, 0), Vector3f(4.5f, 1, 1))};  // points 0-4 lit
  ColourBlockSet set;
  set.add(ColourBlock{{180, 0, 0}, {255, 60, 60}});  // reds: points 0, 1, 4
  f.params.colourBlocks = set.blocks();
  EXPECT_EQ(f.run(s), (Mask{0, 0, 1, 1, 0, 0}));
  // Raise the block's red minimum to 195: point 1 (red 190) comes back.
  set.setBound(0, 0, false, 195);
  f.params.colourBlocks = set.blocks();
  EXPECT_EQ(f.run(s), (Mask{0, 1, 1, 1, 0, 0}));
  // Duplicate and widen the copy to the greys 100..130: point 3 goes (point 5 is unlit anyway).
  const std::size_t c = set.duplicate(0);
  set.setBounds(c, Rgb8{130, 130, 130}, Rgb8{100, 100, 100});  // typed reversed: put in order
  EXPECT_EQ(set.block(c), (ColourBlock{{100, 100, 100}, {130, 130, 130}}));
  f.params.colourBlocks = set.blocks();
  EXPECT_EQ(f.run(s), (Mask{0, 1, 1, 0, 0, 0}));
  // Delete the red block: the reds come back.
  set.remove(0);
  f.params.colourBlocks = set.blocks();
  EXPECT_EQ(f.run(s), (Mask{1, 1, 1, 0, 1, 0}));
  // A bound typed past the other one stops at it; values clamp to 0..255.
  set.setBound(0, 1, true, 20);
  EXPECT_EQ(set.block(0).max.g, 100);
  set.setBound(0, 2, true, 999);
  EXPECT_EQ(set.block(0).max.b, 255);
  EXPECT_THROW(set.setBound(0, 3, true, 1), std::invalid_argument);
  EXPECT_THROW(set.remove(1), std::out_of_range);
}

TEST(ColourBlockEditor, PointsABlockRemoves) {
  const Session s = row({{200, 30, 30}, {190, 40, 20}, {30, 30, 200}, {128, 128, 128}, {250, 0, 0}, {210, 20, 20}});
  const std::vector<AlignedBox3f> spf = {AlignedBox3f(Vector3f(-1, 0, 0), Vector3f(4.5f, 1, 1))};  // 0-4 lit
  const std::vector<ColourBlock> blocks = {ColourBlock{{180, 0, 0}, {255, 60, 60}},
                                           ColourBlock{{195, 0, 0}, {255, 255, 255}}};
  EXPECT_EQ(pointsInBlock(s.cloud(), blocks[0]), (Mask{1, 1, 0, 0, 1, 1}));
  // Block 0 removes the lit reds 0, 1, 4; of those only point 1 (red 190) is in no other block.
  BlockEffect e = blockEffect(s.cloud(), spf, blocks, 0);
  EXPECT_EQ(e.removed, (Mask{1, 1, 0, 0, 1, 0}));
  EXPECT_EQ(e.count, 3u);
  EXPECT_EQ(e.onlyThisBlock, 1u);
  e = blockEffect(s.cloud(), spf, blocks, 1);
  EXPECT_EQ(e.removed, (Mask{1, 0, 0, 0, 1, 0}));
  EXPECT_EQ(e.onlyThisBlock, 0u);
  EXPECT_THROW(blockEffect(s.cloud(), spf, blocks, 2), std::out_of_range);
  EXPECT_EQ(swatchOf(blocks[0]), (Rgb8{218, 30, 30}));
}

TEST(ColourHistogram, CountsPerChannelAndPlaneWithBlocksAsBinRanges) {
  const Session s = row({{0, 0, 0}, {63, 64, 255}, {64, 128, 255}, {255, 255, 255}, {10, 200, 100}});
  const ColourHistogram h(s.cloud(), 4);  // bins of 64
  EXPECT_EQ(h.points(), 5u);
  EXPECT_EQ(h.channel(0), (std::vector<std::size_t>{3, 1, 0, 1}));  // r: 0, 63, 10 | 64 | - | 255
  EXPECT_EQ(h.channel(1), (std::vector<std::size_t>{1, 1, 1, 2}));  // g: 0 | 64 | 128 | 255, 200
  EXPECT_EQ(h.channel(2), (std::vector<std::size_t>{1, 1, 0, 3}));  // b: 0 | 100 | - | 255 x3
  EXPECT_EQ(h.cell(0, 1, 0, 0), 1u);  // (0, 0)
  EXPECT_EQ(h.cell(0, 1, 0, 1), 1u);  // (63, 64)
  EXPECT_EQ(h.cell(0, 1, 1, 2), 1u);  // (64, 128)
  EXPECT_EQ(h.cell(0, 1, 0, 3), 1u);  // (10, 200)
  EXPECT_EQ(h.cell(0, 1, 3, 3), 1u);  // (255, 255)
  EXPECT_EQ(h.cell(1, 2, 3, 1), 1u);  // g 200, b 100
  EXPECT_EQ(h.maxChannelCount(), 3u);
  EXPECT_EQ(h.maxPlaneCount(0, 2), 1u);
  const ColourBlock b{{60, 0, 128}, {130, 63, 255}};
  EXPECT_EQ(h.binRange(b, 0), (std::pair<int, int>{0, 2}));
  EXPECT_EQ(h.binRange(b, 1), (std::pair<int, int>{0, 0}));
  EXPECT_EQ(h.binRange(b, 2), (std::pair<int, int>{2, 3}));
  // Only the masked points.
  const Mask only = {0, 1, 1, 0, 0};
  const ColourHistogram hm(s.cloud(), 4, &only);
  EXPECT_EQ(hm.points(), 2u);
  EXPECT_EQ(hm.channel(0), (std::vector<std::size_t>{1, 1, 0, 0}));
  EXPECT_THROW(ColourHistogram(s.cloud(), 0), std::invalid_argument);
  EXPECT_THROW(h.plane(1, 0), std::invalid_argument);
}
