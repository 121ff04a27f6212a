// PointCloud2 field layouts: decoding and refusal of malformed clouds (plain C++, no master).
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "io/ros/PointCloudDecoder.h"

using namespace ghostlab;
using namespace ghostlab::io;

namespace {

/// Builds a cloud point by point: each point is a list of (offset, bytes) writes.
struct CloudBuilder {
  CloudView view;
  std::vector<std::uint8_t> bytes;
  CloudBuilder(std::uint32_t width, std::uint32_t height, std::uint32_t step, std::vector<CloudField> fields) {
    view.width = width;
    view.height = height;
    view.pointStep = step;
    view.rowStep = width * step;
    view.fields = std::move(fields);
    bytes.assign(std::size_t(width) * height * step, 0);
  }
  template <class T>
  void put(std::size_t point, std::uint32_t offset, T v) {
    std::memcpy(bytes.data() + point * view.pointStep + offset, &v, sizeof(T));
  }
  CloudView done() {
    view.data = bytes.data();
    view.dataSize = bytes.size();
    return view;
  }
};

std::vector<CloudField> xyzFloat() { return {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}}; }

float packedRgb(std::uint32_t rgb) {
  float f;
  std::memcpy(&f, &rgb, 4);
  return f;
}

}  // namespace

TEST(RosPointCloud, PlainXyzKeepsEveryPointInOrder) {
  CloudBuilder b(3, 1, 12, xyzFloat());
  for (int i = 0; i < 3; ++i) {
    b.put(i, 0, 1.0f + i);
    b.put(i, 4, -2.0f * i);
    b.put(i, 8, 0.5f);
  }
  const DecodedCloud d = decodePointCloud(b.done());
  ASSERT_EQ(d.points.size(), 3u);
  EXPECT_FALSE(d.points.hasColour());
  EXPECT_FALSE(d.points.hasIntensity());
  EXPECT_TRUE(d.labels.empty());
  EXPECT_EQ(d.droppedInvalid, 0u);
  EXPECT_FLOAT_EQ(d.points.xyz[3 * 2], 3.0f);
  EXPECT_FLOAT_EQ(d.points.xyz[3 * 2 + 1], -4.0f);
}

TEST(RosPointCloud, PackedRgbFloatAndIntensityAtAnyOffset) {
  // PCL's PointXYZRGB-like padding: x y z _ rgb at 16, intensity (uint16) at 20, step 32.
  auto fields = xyzFloat();
  fields.push_back({"rgb", 16, 7, 1});
  fields.push_back({"intensity", 20, 4, 1});
  CloudBuilder b(2, 1, 32, fields);
  b.put(0, 16, packedRgb(0x00FF8010));
  b.put(1, 16, packedRgb(0x00010203));
  b.put(0, 20, std::uint16_t(1234));
  b.put(1, 20, std::uint16_t(7));
  const DecodedCloud d = decodePointCloud(b.done());
  ASSERT_EQ(d.points.size(), 2u);
  ASSERT_TRUE(d.points.hasColour());
  EXPECT_EQ(d.points.rgb[0], 0xFF);
  EXPECT_EQ(d.points.rgb[1], 0x80);
  EXPECT_EQ(d.points.rgb[2], 0x10);
  EXPECT_EQ(d.points.rgb[3], 1);
  EXPECT_EQ(d.points.rgb[5], 3);
  ASSERT_TRUE(d.points.hasIntensity());
  EXPECT_FLOAT_EQ(d.points.intensity[0], 1234.0f);
  EXPECT_FLOAT_EQ(d.points.intensity[1], 7.0f);
}

TEST(RosPointCloud, RgbaAsUint32IgnoresAlpha) {
  auto fields = xyzFloat();
  fields.push_back({"rgba", 12, 6, 1});
  CloudBuilder b(1, 1, 16, fields);
  b.put(0, 12, std::uint32_t(0x7F102030));
  const DecodedCloud d = decodePointCloud(b.done());
  ASSERT_TRUE(d.points.hasColour());
  EXPECT_EQ(d.points.rgb[0], 0x10);
  EXPECT_EQ(d.points.rgb[1], 0x20);
  EXPECT_EQ(d.points.rgb[2], 0x30);
}

TEST(RosPointCloud, SeparateColourBytesAndFloat64Coordinates) {
  std::vector<CloudField> fields{{"x", 0, 8, 1}, {"y", 8, 8, 1}, {"z", 16, 8, 1},
                                 {"r", 24, 2, 1}, {"g", 25, 2, 1}, {"b", 26, 2, 1}};
  CloudBuilder b(1, 1, 28, fields);
  b.put(0, 0, 1.25);
  b.put(0, 8, -3.5);
  b.put(0, 16, 1e-3);
  b.put(0, 24, std::uint8_t(9));
  b.put(0, 25, std::uint8_t(8));
  b.put(0, 26, std::uint8_t(7));
  const DecodedCloud d = decodePointCloud(b.done());
  ASSERT_EQ(d.points.size(), 1u);
  EXPECT_FLOAT_EQ(d.points.xyz[0], 1.25f);
  EXPECT_FLOAT_EQ(d.points.xyz[1], -3.5f);
  EXPECT_FLOAT_EQ(d.points.xyz[2], 1e-3f);
  EXPECT_EQ(d.points.rgb, (std::vector<std::uint8_t>{9, 8, 7}));
}

TEST(RosPointCloud, OrganizedCloudDropsAndCountsNaN) {
  // 3 rows x 4 columns with row padding (row_step > width * point_step), NaN in 5 cells
  // (one with only z NaN, one infinite).
  CloudBuilder b(4, 3, 12, xyzFloat());
  b.view.rowStep = 4 * 12 + 8;
  b.bytes.assign(std::size_t(b.view.rowStep) * 3, 0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  auto put = [&](int row, int col, float x, float y, float z) {
    std::uint8_t* p = b.bytes.data() + row * b.view.rowStep + col * 12;
    std::memcpy(p, &x, 4);
    std::memcpy(p + 4, &y, 4);
    std::memcpy(p + 8, &z, 4);
  };
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) put(r, c, float(10 * r + c), 0, 1);
  put(0, 0, nan, nan, nan);
  put(1, 1, nan, nan, nan);
  put(1, 2, 1, 2, nan);
  put(2, 3, std::numeric_limits<float>::infinity(), 0, 0);
  put(2, 0, nan, 0, 0);
  const DecodedCloud d = decodePointCloud(b.done());
  EXPECT_EQ(d.droppedInvalid, 5u);
  ASSERT_EQ(d.points.size(), 7u);
  // Row-major order of the survivors: (0,1) (0,2) (0,3) (1,0) (1,3) (2,1) (2,2).
  const float expectX[] = {1, 2, 3, 10, 13, 21, 22};
  for (int i = 0; i < 7; ++i) EXPECT_FLOAT_EQ(d.points.xyz[3 * i], expectX[i]) << i;
}

TEST(RosPointCloud, Uint8LabelFieldGivesTruthCodes) {
  auto fields = xyzFloat();
  fields.push_back({"label", 12, 2, 1});
  CloudBuilder b(3, 1, 16, fields);
  b.put(0, 12, std::uint8_t(1));
  b.put(1, 12, std::uint8_t(3));
  b.put(2, 0, std::numeric_limits<float>::quiet_NaN());
  b.put(2, 12, std::uint8_t(2));
  const DecodedCloud d = decodePointCloud(b.done());
  EXPECT_EQ(d.labels, (std::vector<LabelCode>{1, 3}));
}

TEST(RosPointCloud, WideLabelFieldIsNotTakenAsTruth) {
  auto fields = xyzFloat();
  fields.push_back({"label", 12, 6, 1});  // SemanticKITTI-style uint32 class
  CloudBuilder b(1, 1, 16, fields);
  EXPECT_TRUE(decodePointCloud(b.done()).labels.empty());
}

TEST(RosPointCloud, BigEndianIsRefusedClearly) {
  CloudBuilder b(1, 1, 12, xyzFloat());
  b.view.bigEndian = true;
  try {
    decodePointCloud(b.done());
    FAIL() << "big-endian accepted";
  } catch (const CloudError& e) {
    EXPECT_EQ(e.fault, CloudFault::BigEndian);
    EXPECT_NE(std::string(e.what()).find("big-endian"), std::string::npos);
  }
}

TEST(RosPointCloud, MalformedCloudsNameTheirFault) {
  auto faultOf = [](CloudBuilder b) {
    try {
      decodePointCloud(b.done());
    } catch (const CloudError& e) {
      return e.fault;
    }
    ADD_FAILURE() << "accepted";
    return CloudFault::BadFieldType;
  };
  {  // no z
    CloudBuilder b(2, 1, 12, {{"x", 0, 7, 1}, {"y", 4, 7, 1}});
    EXPECT_EQ(faultOf(b), CloudFault::MissingField);
  }
  {  // point_step 8 but z at offset 8
    CloudBuilder b(2, 1, 8, xyzFloat());
    EXPECT_EQ(faultOf(b), CloudFault::BadPointStep);
  }
  {  // row_step shorter than a row
    CloudBuilder b(2, 1, 12, xyzFloat());
    b.view.rowStep = 12;
    EXPECT_EQ(faultOf(b), CloudFault::BadPointStep);
  }
  {  // one byte missing
    CloudBuilder b(2, 1, 12, xyzFloat());
    b.bytes.pop_back();
    EXPECT_EQ(faultOf(b), CloudFault::SizeMismatch);
  }
  {  // width says 3, data holds 2 points
    CloudBuilder b(2, 1, 12, xyzFloat());
    b.view.width = 3;
    b.view.rowStep = 36;
    EXPECT_EQ(faultOf(b), CloudFault::SizeMismatch);
  }
  {  // datatype 9 does not exist
    auto f = xyzFloat();
    f.push_back({"intensity", 12, 9, 1});
    CloudBuilder b(1, 1, 16, f);
    EXPECT_EQ(faultOf(b), CloudFault::BadFieldType);
  }
}
#endif  // GHOSTLAB_WITH_ROS
