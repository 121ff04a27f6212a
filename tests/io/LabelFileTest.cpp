#include "io/LabelFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "TempDir.h"

namespace ghostlab::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

TEST(LabelFile, RoundTripsEveryCode) {
  TempDir d;
  LabelLayer layer;
  for (int i = 0; i < 256; ++i) layer.codes.push_back(LabelCode(i));
  writeLabelFile(d / "a.label", layer);
  EXPECT_EQ(fs::file_size(d / "a.label"), 256u * 4u);
  const LabelLayer back = readLabelFile(d / "a.label", 256);
  EXPECT_EQ(back.codes, layer.codes);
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

TEST(LabelFile, ValueBeyondCodesIsRefused) {
  TempDir d;
  writeLabelValues(d / "kitti.label", {1u, 252u, 256u});
  EXPECT_THROW(readLabelFile(d / "kitti.label", 3), std::runtime_error);
}

TEST(LabelFile, MissingFileIsRefused) {
  TempDir d;
  EXPECT_THROW(readLabelFile(d / "none.label", 0), std::runtime_error);
}

}  // namespace
}  // namespace ghostlab::io
