// The snapshot metric on hand-made images: what counts as a differing pixel, and the diff image.
#include <gtest/gtest.h>

#include "tests/ui/SnapshotCompare.h"

namespace ghostlab::ui::snapshot {
namespace {

RgbaImage flat(int w, int h, std::uint8_t v) {
  RgbaImage img;
  img.width = w;
  img.height = h;
  img.pixels.assign(std::size_t(w) * h * 4, v);
  for (std::size_t i = 3; i < img.pixels.size(); i += 4) img.pixels[i] = 255;
  return img;
}

TEST(SnapshotCompare, IdenticalImagesHaveNoDifferingPixel) {
  const auto a = flat(8, 4, 100);
  const auto d = compareImages(a, a);
  EXPECT_TRUE(d.sameSize);
  EXPECT_EQ(d.total, 32u);
  EXPECT_EQ(d.differing, 0u);
  EXPECT_EQ(d.fraction(), 0.0);
}

TEST(SnapshotCompare, APixelDiffersOnlyBeyondTheTolerance) {
  const auto base = flat(8, 4, 100);
  auto img = base;
  img.at(1, 1)[2] = 100 + kDefaultTolerance;      // at the tolerance: same
  img.at(5, 2)[0] = 100 + kDefaultTolerance + 1;  // beyond: differs
  img.at(6, 3)[3] = 0;                            // alpha is ignored
  const auto d = compareImages(img, base);
  EXPECT_EQ(d.differing, 1u);
  EXPECT_EQ(d.maxChannelDifference, kDefaultTolerance + 1);
  EXPECT_DOUBLE_EQ(d.fraction(), 1.0 / 32);
  const auto* marked = d.diff.at(5, 2);
  EXPECT_EQ(int(marked[0]), 255);
  EXPECT_EQ(int(marked[1]), 0);
  EXPECT_EQ(int(marked[2]), 255);
  EXPECT_EQ(int(d.diff.at(1, 1)[0]), 33);  // the baseline dimmed to a third
}

TEST(SnapshotCompare, DifferentSizesAlwaysFail) {
  const auto d = compareImages(flat(8, 4, 0), flat(4, 8, 0));
  EXPECT_FALSE(d.sameSize);
  EXPECT_EQ(d.fraction(), 1.0);
}

}  // namespace
}  // namespace ghostlab::ui::snapshot
