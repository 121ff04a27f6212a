#include "io/LabelFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "TempDir.h"

namespace ghostlab::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

TEST(LabelFile, RoundTripsEveryCodeOfTheBuiltInClasses) {
  TempDir d;
  LabelLayer layer;
  const int codes = label::kOtherBase + 2;  // unknown, static, 240 ghosts, dynamic, noise
  for (int i = 0; i < codes; ++i) layer.codes.push_back(LabelCode(i));
  writeLabelFile(d / "a.label", layer);
  EXPECT_EQ(fs::file_size(d / "a.label"), std::uintmax_t(codes) * 4u);
  const std::vector<std::uint32_t> values = readLabelValues(d / "a.label");
  EXPECT_EQ(values[241], 241u);  // ghost of robot 239
  EXPECT_EQ(values[242], 254u);  // dynamic, not a robot
  EXPECT_EQ(values[243], 255u);  // sensor noise
  const LabelLayer back = readLabelFile(d / "a.label", std::size_t(codes));
  EXPECT_EQ(back.codes, layer.codes);
  EXPECT_TRUE(back.foreign.empty());
  // A code of no class cannot be written.
  layer.codes.push_back(LabelCode(label::kOtherBase + 2));
  EXPECT_THROW(writeLabelFile(d / "b.label", layer), std::invalid_argument);
}

TEST(LabelFile, IsLittleEndianUint32PerPoint) {
  TempDir d;
  writeLabelValues(d / "raw.label", {0x00010003u, 2u});
  std::ifstream in(d / "raw.label", std::ios::binary);
  unsigned char b[8];
  in.read(reinterpret_cast<char*>(b), 8);
  const unsigned char expected[8] = {3, 0, 1, 0, 2, 0, 0, 0};
  for (int i = 0; i < 8; ++i) EXPECT_EQ(b[i], expected[i]) << i;
  // The instance id in the high 16 bits is ignored on reading.
  const LabelLayer layer = readLabelFile(d / "raw.label", 2);
  EXPECT_EQ(layer.codes, (std::vector<LabelCode>{3, 2}));
}

TEST(LabelFile, WrongCountIsRefusedNamingTheFile) {
  TempDir d;
  LabelLayer layer;
  layer.codes.assign(10, label::kStatic);
  writeLabelFile(d / "a.label", layer);
  try {
    readLabelFile(d / "a.label", 11);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find((d / "a.label").string()), std::string::npos) << msg;
    EXPECT_NE(msg.find("10 labels"), std::string::npos) << msg;
    EXPECT_NE(msg.find("11 points"), std::string::npos) << msg;
  }
}

TEST(LabelFile, PartialValueIsRefused) {
  TempDir d;
  {
    std::ofstream out(d / "odd.label", std::ios::binary);
    out.write("\1\0\0\0\2\0", 6);
  }
  EXPECT_THROW(readLabelValues(d / "odd.label"), std::runtime_error);
}

TEST(LabelFile, IdsOfNoClassAreKeptShownUnknownAndWrittenBackUnchanged) {
  TempDir d;
  // 252 and 256 are SemanticKITTI classes (moving-car, moving-on-rails) GhostLab has not;
  // the last has instance bits.
  writeLabelValues(d / "kitti.label", {1u, 252u, 256u | (9u << 16), 256u, 2u});
  LabelLayer layer = readLabelFile(d / "kitti.label", 5);
  EXPECT_EQ(layer.codes, (std::vector<LabelCode>{label::kStatic, 0, 0, 0, label::ghostOf(0)}));
  EXPECT_EQ(layer.foreign, (std::vector<ForeignLabel>{{1, 252u}, {2, 256u | (9u << 16)}, {3, 256u}}));
  EXPECT_EQ(foreignLabelNote(d / "kitti.label", layer),
            (d / "kitti.label").string() +
                ": class id 252 (1 point), 256 (2 points) are in no class of the class file: shown as unknown, "
                "written back unchanged");
  // Relabeled points are written with their new class; the others as they were.
  layer.codes[3] = label::kStatic;
  writeLabelFile(d / "back.label", layer);
  EXPECT_EQ(readLabelValues(d / "back.label"), (std::vector<std::uint32_t>{1u, 252u, 256u | (9u << 16), 1u, 2u}));
  EXPECT_EQ(foreignLabelNote(d / "x.label", LabelLayer{}), "");
}

TEST(LabelFile, FollowsTheClassFileIds) {
  TempDir d;
  const LabelClasses mine = LabelClasses::from({
      {"unlabeled", ClassRole::Unknown, 0, Rgb8{}, ""},
      {"wall", ClassRole::Static, 50, Rgb8{}, ""},
      {"mate", ClassRole::Ghost, 1000, std::nullopt, ""},
      {"person", ClassRole::Other, 30, Rgb8{}, ""},
  });
  LabelLayer layer;
  layer.codes = {label::kStatic, label::ghostOf(2), label::kOtherBase, label::kUnknown};
  writeLabelFile(d / "mine.label", layer, mine);
  EXPECT_EQ(readLabelValues(d / "mine.label"), (std::vector<std::uint32_t>{50u, 1002u, 30u, 0u}));
  EXPECT_EQ(readLabelFile(d / "mine.label", 4, mine).codes, layer.codes);
  // Read with the built-in classes: 50 is ghost of robot 48, 1002 and 30... 30 is ghost of 28.
  const LabelLayer asBuiltIn = readLabelFile(d / "mine.label", 4);
  EXPECT_EQ(asBuiltIn.codes, (std::vector<LabelCode>{label::ghostOf(48), 0, label::ghostOf(28), 0}));
  EXPECT_EQ(asBuiltIn.foreign, (std::vector<ForeignLabel>{{1, 1002u}}));
}

TEST(LabelFile, MissingFileIsRefused) {
  TempDir d;
  EXPECT_THROW(readLabelFile(d / "none.label", 0), std::runtime_error);
}

}  // namespace
}  // namespace ghostlab::io
