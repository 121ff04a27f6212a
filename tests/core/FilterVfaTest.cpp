// The visual-focus-of-attention filter: explicit SPF/IBF sets, and their automatic construction.
#include <gtest/gtest.h>

#include "core/filters/ColourBlockBuilder.h"
#include "core/filters/SpotlightBuilder.h"
#include "core/filters/VfaFilter.h"
#include "FilterTestData.h"

using namespace ghostlab;
using Eigen::Vector3f;

TEST(VfaFilter, KeepsPointsInASpotlightAndInNoColourBlock) {
  const std::vector<Vector3f> pts = {{0.5f, 0.5f, 0.5f}, {0.5f, 0.5f, 0.5f}, {1.5f, 0.5f, 0.5f},
                                     {2.5f, 2.5f, 2.5f}, {1.0f, 1.0f, 1.0f}};
  const std::vector<Rgb8> cols = {{10, 10, 10}, {200, 30, 30}, {10, 10, 10}, {10, 10, 10}, {200, 30, 30}};
  const Session s = test::cloudOf(pts, cols);
  VfaFilter f;
  f.params.autoSpotlights = false;
  f.params.autoColourBlocks = false;
  f.params.spotlights = {Eigen::AlignedBox3f(Vector3f(0, 0, 0), Vector3f(1, 1, 1)),
                         Eigen::AlignedBox3f(Vector3f(1.2f, 0, 0), Vector3f(2, 1, 1))};
  f.params.colourBlocks = {ColourBlock{{180, 0, 0}, {255, 60, 60}}};
  // In box 1; in box 1 but red; in box 2; in no box; on box 1's corner (inclusive) but red.
  EXPECT_EQ(f.run(s), (Mask{1, 0, 1, 0, 0}));
  f.params.colourBlocks.clear();
  EXPECT_EQ(f.run(s), (Mask{1, 1, 1, 0, 1}));
}

TEST(VfaFilter, ApplyMatchesAPlainLoopOnManyPoints) {
  // More points than one block, sizes not a multiple of it.
  std::vector<float> xyz;
  std::vector<std::uint8_t> rgb;
  for (int i = 0; i < 1000; ++i) {
    xyz.insert(xyz.end(), {float(i % 10) * 0.5f, float((i / 10) % 10) * 0.5f, float(i / 100) * 0.5f});
    rgb.insert(rgb.end(), {std::uint8_t(i % 256), std::uint8_t((i * 7) % 256), std::uint8_t((i * 13) % 256)});
  }
  const std::vector<Eigen::AlignedBox3f> boxes = {Eigen::AlignedBox3f(Vector3f(0, 0, 0), Vector3f(2, 5, 1)),
                                                  Eigen::AlignedBox3f(Vector3f(3, 3, 3), Vector3f(5, 5, 5))};
  const std::vector<ColourBlock> blocks = {ColourBlock{{0, 0, 0}, {100, 255, 255}}};
  std::vector<std::uint8_t> keep(1000);
  VfaFilter::apply(xyz.data(), rgb.data(), 1000, boxes, blocks, keep.data());
  for (int i = 0; i < 1000; ++i) {
    const Vector3f p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    const bool in = boxes[0].contains(p) || boxes[1].contains(p);
    const bool blocked = blocks[0].contains({rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]});
    EXPECT_EQ(keep[std::size_t(i)], std::uint8_t(in && !blocked)) << i;
  }
}

TEST(ColourBlockBuilder, FitsMeanPlusMinusOneSdOfTheSideColours) {
  Robot r;
  r.body.colours = {Rgb8{100, 50, 0}, Rgb8{120, 50, 0}, Rgb8{100, 70, 0}, Rgb8{120, 70, 0}, Rgb8{0, 0, 255}};
  ColourBlockParams p;
  p.minHalfWidth = 0.0f;
  // Side colours (top excluded): mean (110, 60, 0), SD (10, 10, 0).
  const auto blocks = buildColourBlocks({r}, p);
  ASSERT_EQ(blocks.size(), 1u);
  EXPECT_EQ(blocks[0], (ColourBlock{{100, 50, 0}, {120, 70, 0}}));
  p.minHalfWidth = 12.0f;
  EXPECT_EQ(buildColourBlocks({r}, p)[0], (ColourBlock{{98, 48, 0}, {122, 72, 12}}));
  Robot unset;  // all black: no block
  EXPECT_TRUE(buildColourBlocks({unset}, p).empty());
}

namespace {
// A 4 x 4 x 3.5 m room sampled every 5 cm on its six faces, with a robot at (1.5, 2) whose
// sensor is 0.5 m up, and a table top (1 m high) in one corner.
Session roomSession(std::vector<Vector3f>& faces) {
  const float X = 4, Y = 4, Z = 3.5f, h = 0.05f;
  for (float a = 0; a <= X; a += h)
    for (float b = 0; b <= Y; b += h) {
      faces.emplace_back(a, b, 0.0f);
      faces.emplace_back(a, b, Z);
    }
  for (float a = 0; a <= X; a += h)
    for (float c = 0; c <= Z; c += h) {
      faces.emplace_back(a, 0.0f, c);
      faces.emplace_back(a, Y, c);
      faces.emplace_back(0.0f, a, c);
      faces.emplace_back(X, a, c);
    }
  std::vector<Vector3f> pts = faces;
  for (float a = 3.0f; a <= 3.8f; a += h)
    for (float b = 3.0f; b <= 3.8f; b += h) pts.emplace_back(a, b, 1.0f);
  Session s = test::teamOf(1);
  test::addFrame(s, 0, 0.0, Pose2{1.5, 2, 0}, Eigen::Vector3d(1.5, 2, 0.5), pts);
  return s;
}
}  // namespace

TEST(SpotlightBuilder, BoxesBoundTheWallsFloorAndCeiling) {
  std::vector<Vector3f> faces;
  const Session s = roomSession(faces);
  const auto boxes = buildSpotlights(s, SpotlightParams{});
  // Four walls, floor, ceiling: six boxes after merging.
  EXPECT_EQ(boxes.size(), 6u);
  auto inAny = [&](const Vector3f& p) {
    for (const auto& b : boxes)
      if (b.contains(p)) return true;
    return false;
  };
  for (const Vector3f& p : faces) ASSERT_TRUE(inAny(p)) << p.transpose();
  // The room's inside is dark: its centre, a point 0.2 m off a wall, the table top.
  EXPECT_FALSE(inAny({2.0f, 2.0f, 1.5f}));
  EXPECT_FALSE(inAny({0.2f, 2.0f, 1.5f}));
  EXPECT_FALSE(inAny({3.4f, 3.4f, 1.0f}));
  // Each box is thin on one axis: at most 0.1 m plus twice the padding.
  for (const auto& b : boxes) EXPECT_LE(b.sizes().minCoeff(), 0.1f + 1e-4f) << b.min().transpose();
}

TEST(SpotlightBuilder, RejectsOutOfRangeParameters) {
  SpotlightParams p;
  p.distantFraction = 1.5f;
  EXPECT_THROW(validate(p), std::invalid_argument);
  p = {};
  p.slices = 0;
  EXPECT_THROW(validate(p), std::invalid_argument);
}
