// Clouds written by PCL itself (not by GhostLab), read as one-frame sessions.
#include "io/CloudFileReader.h"

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cmath>
#include <limits>

#include "TempDir.h"
#include "io/PathOpener.h"

namespace ghostlab::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// A 640x480 organized depth image: pixel (u, v) valid unless (u + 3v) % 5 == 0 or it
/// lies in the top-left 100x50 block; colour from the pixel coordinates.
pcl::PointCloud<pcl::PointXYZRGBA> depthImage(std::size_t& valid) {
  pcl::PointCloud<pcl::PointXYZRGBA> c(640, 480);
  c.is_dense = false;
  valid = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      pcl::PointXYZRGBA& p = c.at(u, v);
      p.r = std::uint8_t(u % 256);
      p.g = std::uint8_t(v % 256);
      p.b = std::uint8_t((u + v) % 256);
      p.a = 255;
      if ((u + 3 * v) % 5 == 0 || (u < 100 && v < 50)) {
        p.x = p.y = p.z = kNaN;
      } else {
        p.z = 1.0f + 0.001f * float(v);
        p.x = (float(u) - 320.0f) / 525.0f * p.z;
        p.y = (float(v) - 240.0f) / 525.0f * p.z;
        ++valid;
      }
    }
  return c;
}

TEST(CloudFileReader, OrganizedNaNBinaryCompressedRgbaPcd) {
  TempDir d;
  std::size_t valid = 0;
  const auto cloud = depthImage(valid);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed((d / "depth.pcd").string(), cloud), 0);
  const Session s = openPath(d / "depth.pcd");
  ASSERT_EQ(s.frames().size(), 1u);
  EXPECT_EQ(s.pointCount(), valid);
  EXPECT_EQ(s.frames()[0].meta.droppedInvalid, 640u * 480u - valid);
  EXPECT_EQ(s.robots.size(), 1u);
  // Point k of the session is the k-th valid pixel, in row-major order, with its colour.
  std::size_t k = 0;
  bool allMatch = true;
  for (int v = 0; v < 480 && allMatch; ++v)
    for (int u = 0; u < 640; ++u) {
      const auto& p = cloud.at(u, v);
      if (!std::isfinite(p.x)) continue;
      allMatch = allMatch && s.cloud().xyz[3 * k] == p.x && s.cloud().xyz[3 * k + 1] == p.y &&
                 s.cloud().xyz[3 * k + 2] == p.z && s.cloud().rgb[3 * k] == p.r && s.cloud().rgb[3 * k + 1] == p.g &&
                 s.cloud().rgb[3 * k + 2] == p.b;
      ++k;
    }
  EXPECT_TRUE(allMatch) << "first mismatch before point " << k;
  EXPECT_EQ(k, valid);
}

TEST(CloudFileReader, ADepthCamerasCloudIsInTheOpticalFrameAndNoRobotCarriesIt) {
  // Organized with the identity VIEWPOINT, as depth-camera drivers write it: y down, z forward.
  TempDir d;
  std::size_t valid = 0;
  auto cloud = depthImage(valid);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed((d / "depth.pcd").string(), cloud), 0);
  const Session s = openPath(d / "depth.pcd");
  EXPECT_EQ(s.up, UpConvention::Optical);
  ASSERT_EQ(s.robots.size(), 1u);
  EXPECT_FALSE(s.robots[0].hasBody);
  EXPECT_EQ(s.robots[0].sensor, SensorKind::DepthCamera);
  EXPECT_TRUE(s.hasColour());
  // The same image with a real sensor pose is a world's cloud: z up.
  cloud.sensor_origin_ = Eigen::Vector4f(1, 2, 0.5f, 0);
  ASSERT_EQ(pcl::io::savePCDFileBinaryCompressed((d / "posed.pcd").string(), cloud), 0);
  EXPECT_EQ(openPath(d / "posed.pcd").up, UpConvention::ZUp);
}

TEST(CloudFileReader, AnUnorganizedCloudsUpIsWhatItsFloorSays) {
  // A floor under z (a room scan): z up. The same scene turned into the optical frame
  // (x, y, z) -> (x, -z, y): the floor lies under -y, and the cloud reads optical.
  TempDir d;
  pcl::PointCloud<pcl::PointXYZ> zUp, optical;
  auto add = [&](float x, float y, float z) {
    zUp.push_back(pcl::PointXYZ(x, y, z));
    optical.push_back(pcl::PointXYZ(x, -z, y));
  };
  for (float x = -2; x <= 2; x += 0.05f)
    for (float y = 0.5f; y <= 4; y += 0.05f) add(x, y, -0.8f);  // the floor, 0.8 m below the sensor
  for (float x = -0.3f; x <= 0.3f; x += 0.05f)
    for (float z = -0.8f; z <= 0.4f; z += 0.05f) add(x, 2.0f, z);  // a post
  ASSERT_EQ(pcl::io::savePLYFileBinary((d / "z.ply").string(), zUp), 0);
  ASSERT_EQ(pcl::io::savePLYFileBinary((d / "optical.ply").string(), optical), 0);
  EXPECT_EQ(openPath(d / "z.ply").up, UpConvention::ZUp);
  EXPECT_EQ(openPath(d / "optical.ply").up, UpConvention::Optical);
  EXPECT_FALSE(openPath(d / "z.ply").robots[0].hasBody);
}

TEST(CloudFileReader, FloatPackedRgbAsciiPcd) {
  // Old-style clouds carry rgb as a float whose bits are 0x00RRGGBB.
  TempDir d;
  {
    std::ofstream out(d / "old.pcd");
    float packed;
    const std::uint32_t bits = 0x00FF8040u;
    std::memcpy(&packed, &bits, 4);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", packed);
    out << "# .PCD v.7\nVERSION .7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
           "WIDTH 3\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n"
        << "1 2 3 " << buf << "\nnan nan nan " << buf << "\n-1 0.5 2 " << buf << "\n";
  }
  const Session s = openPath(d / "old.pcd");
  ASSERT_EQ(s.pointCount(), 2u);
  EXPECT_EQ(s.frames()[0].meta.droppedInvalid, 1u);
  EXPECT_EQ(s.cloud().xyz, (std::vector<float>{1, 2, 3, -1, 0.5f, 2}));
  EXPECT_EQ(s.cloud().rgb, (std::vector<std::uint8_t>{0xFF, 0x80, 0x40, 0xFF, 0x80, 0x40}));
}

TEST(CloudFileReader, BinaryPcdWithIntensity) {
  TempDir d;
  pcl::PointCloud<pcl::PointXYZI> c;
  for (int i = 0; i < 10; ++i) {
    pcl::PointXYZI p;
    p.x = float(i);
    p.y = -float(i);
    p.z = 0.25f;
    p.intensity = float(100 + i);
    c.push_back(p);
  }
  ASSERT_EQ(pcl::io::savePCDFileBinary((d / "i.pcd").string(), c), 0);
  const Session s = openPath(d / "i.pcd");
  ASSERT_EQ(s.pointCount(), 10u);
  EXPECT_EQ(s.cloud().intensity[7], 107.0f);
  EXPECT_EQ(s.cloud().xyz[3 * 7 + 1], -7.0f);
  EXPECT_EQ(s.frames()[0].meta.droppedInvalid, 0u);
}

TEST(CloudFileReader, BinaryAndAsciiPlyWithColour) {
  TempDir d;
  pcl::PointCloud<pcl::PointXYZRGB> c;
  for (int i = 0; i < 6; ++i) {
    pcl::PointXYZRGB p;
    p.x = 0.5f * float(i);
    p.y = 1.0f;
    p.z = -2.0f;
    p.r = std::uint8_t(40 * i);
    p.g = 7;
    p.b = std::uint8_t(255 - i);
    c.push_back(p);
  }
  pcl::PLYWriter w;
  ASSERT_EQ(w.write((d / "b.ply").string(), c, true), 0);
  ASSERT_EQ(w.write((d / "a.ply").string(), c, false), 0);
  for (const char* f : {"b.ply", "a.ply"}) {
    const Session s = openPath(d / f);
    ASSERT_EQ(s.pointCount(), 6u) << f;
    EXPECT_EQ(s.cloud().xyz[3 * 5], 2.5f) << f;
    EXPECT_EQ(s.cloud().rgb[3 * 5], 200) << f;
    EXPECT_EQ(s.cloud().rgb[3 * 5 + 1], 7) << f;
    EXPECT_EQ(s.cloud().rgb[3 * 5 + 2], 250) << f;
  }
}

}  // namespace
}  // namespace ghostlab::io
