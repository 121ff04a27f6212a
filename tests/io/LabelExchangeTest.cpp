// Label export / import round trips (PCD label field, SemanticKITTI .label) and refusals.
#include <gtest/gtest.h>

#include <cstring>

#include "io/LabelExchange.h"
#include "io/LabelFile.h"
#include "io/PcdReader.h"
#include "io/PcdWriter.h"
#include "tests/io/TempDir.h"

// A namespace of its own: this file shares a unity batch with other tests (tests/CMakeLists.txt).
namespace label_exchange_test {

using namespace ghostlab;
using namespace ghostlab::io;

namespace {

FusedCloud fiveP() {
  FusedCloud c;
  for (int i = 0; i < 5; ++i) {
    c.xyz.insert(c.xyz.end(), {0.5f * float(i), -1.25f * float(i), 3.0f + float(i)});
    c.rgb.insert(c.rgb.end(), {10, 20, 30});
    c.intensity.push_back(0);
  }
  return c;
}

LabelLayer layer(std::initializer_list<int> v) {
  LabelLayer l;
  for (int c : v) l.codes.push_back(LabelCode(c));
  return l;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// A PCD with x and a `label` field of the given type holding `values`.
template <class T>
void writeLabelPcd(const std::filesystem::path& file, FieldType type, std::vector<T> values) {
  PointTable t;
  t.addField("x", FieldType::Float32);
  t.addField("label", type);
  t.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    t.set(i, t.fields[0], float(i));
    t.set(i, t.fields[1], values[i]);
  }
  writeBinaryPcd(file, t);
}

}  // namespace

TEST(LabelExchange, PcdRoundTripKeepsPointsAndCodes) {
  test::TempDir dir;
  const FusedCloud cloud = fiveP();
  // The last is sensor noise: its code is 243, its id in the file 255.
  const LabelLayer labels = layer({0, 1, 2, 3, label::kOtherBase + 1});
  exportLabels(dir / "labels.pcd", cloud, labels);
  EXPECT_EQ(importLabels(dir / "labels.pcd", 5).codes, labels.codes);

  const PointTable t = readPcd(dir / "labels.pcd");
  ASSERT_EQ(t.size(), 5u);
  const PointField* x = t.field("x");
  const PointField* z = t.field("z");
  const PointField* lab = t.field("label");
  ASSERT_TRUE(x && z && lab);
  EXPECT_EQ(lab->type, FieldType::UInt32);
  float xv, zv;
  std::memcpy(&xv, t.data.data() + 3 * t.pointStep + x->offset, 4);
  std::memcpy(&zv, t.data.data() + 3 * t.pointStep + z->offset, 4);
  EXPECT_FLOAT_EQ(xv, 1.5f);
  EXPECT_FLOAT_EQ(zv, 6.0f);
  std::uint32_t noise = 0;
  std::memcpy(&noise, t.data.data() + 4 * t.pointStep + lab->offset, 4);
  EXPECT_EQ(noise, 255u);
  // No temporary left beside it.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
}

TEST(LabelExchange, SemanticKittiRoundTrip) {
  test::TempDir dir;
  const LabelLayer labels = layer({1, 1, 4, 0, 2});
  exportLabels(dir / "hand.LABEL", fiveP(), labels);
  EXPECT_EQ(std::filesystem::file_size(dir / "hand.LABEL"), 20u);
  EXPECT_EQ(importLabels(dir / "hand.LABEL", 5).codes, labels.codes);
}

TEST(LabelExchange, WrongPointCountIsRefusedWithAClearMessage) {
  test::TempDir dir;
  exportLabels(dir / "a.pcd", fiveP(), layer({0, 1, 2, 3, 4}));
  exportLabels(dir / "a.label", fiveP(), layer({0, 1, 2, 3, 4}));
  const std::string pcd = messageOf([&] { importLabels(dir / "a.pcd", 6); });
  EXPECT_NE(pcd.find("a.pcd: 5 labels for a session of 6 points"), std::string::npos) << pcd;
  const std::string kitti = messageOf([&] { importLabels(dir / "a.label", 4); });
  EXPECT_NE(kitti.find("a.label"), std::string::npos) << kitti;
  EXPECT_NE(kitti.find("5 labels for a session of 4 points"), std::string::npos) << kitti;
  EXPECT_THROW(exportLabels(dir / "b.pcd", fiveP(), layer({0, 1})), std::invalid_argument);
  EXPECT_THROW(exportLabels(dir / "b.label", fiveP(), layer({0, 1})), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "b.pcd"));
}

TEST(LabelExchange, PcdLabelFieldTypesAndBadValues) {
  test::TempDir dir;
  writeLabelPcd<std::uint8_t>(dir / "u8.pcd", FieldType::UInt8, {0, 1, 7});
  EXPECT_EQ(importLabelsPcd(dir / "u8.pcd", 3).codes, layer({0, 1, 7}).codes);
  writeLabelPcd<float>(dir / "f.pcd", FieldType::Float32, {2.0f, 1.0f});
  EXPECT_EQ(importLabelsPcd(dir / "f.pcd", 2).codes, layer({2, 1}).codes);
  // SemanticKITTI instance bits above the low 16 are ignored.
  writeLabelPcd<std::uint32_t>(dir / "inst.pcd", FieldType::UInt32, {5u | (7u << 16), 1u});
  EXPECT_EQ(importLabelsPcd(dir / "inst.pcd", 2).codes, layer({5, 1}).codes);

  writeLabelPcd<float>(dir / "half.pcd", FieldType::Float32, {2.5f});
  EXPECT_NE(messageOf([&] { importLabelsPcd(dir / "half.pcd", 1); }).find("half.pcd: label of point 0"), std::string::npos);
  writeLabelPcd<std::int32_t>(dir / "neg.pcd", FieldType::Int32, {1, -3});
  EXPECT_NE(messageOf([&] { importLabelsPcd(dir / "neg.pcd", 2); }).find("label of point 1"), std::string::npos);
  // An id that is no class (300) reads as unknown and is written back as it was.
  writeLabelPcd<std::uint16_t>(dir / "big.pcd", FieldType::UInt16, {300, 1});
  const LabelLayer big = importLabelsPcd(dir / "big.pcd", 2);
  EXPECT_EQ(big.codes, layer({0, 1}).codes);
  EXPECT_EQ(big.foreign, (std::vector<ForeignLabel>{{0, 300u}}));
  exportLabels(dir / "big-back.label", fiveP(), LabelLayer{{0, 1, 1, 1, 1}, big.foreign});
  EXPECT_EQ(readLabelValues(dir / "big-back.label"), (std::vector<std::uint32_t>{300, 1, 1, 1, 1}));

  PointTable noLabel;
  noLabel.addField("x", FieldType::Float32);
  noLabel.resize(2);
  writeBinaryPcd(dir / "plain.pcd", noLabel);
  EXPECT_NE(messageOf([&] { importLabels(dir / "plain.pcd", 2); }).find("plain.pcd: has no \"label\" field"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { importLabels(dir / "labels.txt", 2); }).find("labels.txt: unknown label file type"),
            std::string::npos);
}

}  // namespace label_exchange_test
