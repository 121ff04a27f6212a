#include "io/KthLayout.h"

#include <gtest/gtest.h>

#include "SessionFixtures.h"
#include "TempDir.h"
#include "io/PathOpener.h"
#include "io/PcdHeader.h"
#include "io/PcdReader.h"

namespace ghostlab::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

TEST(KthLayout, WritesScansInWorldFrameWithViewpointAndGtCloud) {
  TempDir d;
  const Session s = test::handBuiltSession();
  writeKth(s, d / "kth");
  const PcdHeader h = readPcdHeader(d / "kth/pcd/000002.pcd");
  ASSERT_EQ(h.fields.size(), 4u);
  EXPECT_EQ(h.fields[0].name, "x");
  EXPECT_EQ(h.fields[3].name, "intensity");
  EXPECT_EQ(h.encoding, PcdEncoding::Binary);
  EXPECT_EQ(h.points, s.frames()[2].count);
  EXPECT_TRUE(h.viewpoint.isApprox(s.frames()[2].meta.sensorPose, 1e-12));
  const PointTable scan = readPcd(d / "kth/pcd/000002.pcd");
  EXPECT_EQ(std::memcmp(scan.data.data(), s.cloud().xyz.data() + 3 * s.frames()[2].offset, 12), 0);  // world xyz, exact
  const PointTable gt = readPcd(d / "kth/gt_cloud.pcd");
  ASSERT_EQ(gt.size(), s.pointCount());
  std::size_t dynamic = 0;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    float v;
    std::memcpy(&v, gt.data.data() + i * gt.pointStep + 12, 4);
    dynamic += v == 1.0f;
  }
  EXPECT_EQ(dynamic, s.truth().countGhosts());
}

TEST(KthLayout, RoundTripKeepsPointsIntensityTruthAndPoses) {
  TempDir d;
  const Session s = test::handBuiltSession();
  writeKth(s, d / "kth");
  const Session back = openPath(d / "kth");
  ASSERT_EQ(back.frames().size(), s.frames().size());
  ASSERT_EQ(back.pointCount(), s.pointCount());
  // The layout names no robots: they are inferred from pose continuity (the fixture's two
  // robots are told apart; tests/io/KthRobotInferenceTest measures it on the family).
  ASSERT_EQ(back.robots.size(), s.robots.size());
  test::expectSameBytes(back.cloud().intensity, s.cloud().intensity, "intensity");
  ASSERT_TRUE(back.hasTruth());
  for (std::size_t i = 0; i < s.pointCount(); ++i) {
    const LabelCode want = label::isGhost(s.truth().codes[i]) ? label::ghostOf(0) : label::kStatic;
    ASSERT_EQ(back.truth().codes[i], want) << i;
  }
  for (std::size_t f = 0; f < s.frames().size(); ++f) {
    EXPECT_EQ(back.frames()[f].count, s.frames()[f].count);
    // %.17g text of the quaternion: equal to double rounding.
    EXPECT_TRUE(back.frames()[f].meta.sensorPose.isApprox(s.frames()[f].meta.sensorPose, 1e-12)) << f;
  }
  // World points go to the sensor frame and back through float storage: equal to a few
  // float ulps of coordinates below 10 m (ulp 1e-6 m).
  // (The fixture's first point of each frame holds a 3.4e38 stress value: skipped.)
  for (std::size_t i = 0; i < s.pointCount(); ++i) {
    if (s.frames()[s.frameOfPoint(i)].offset == i) continue;
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(back.cloud().xyz[3 * i + a], s.cloud().xyz[3 * i + a], 1e-5f) << i;
  }
}

TEST(KthLayout, WritingWhatWasReadGivesTheSameScans) {
  TempDir d;
  writeKth(test::handBuiltSession(), d / "a");
  const Session once = openPath(d / "a");
  writeKth(once, d / "b");
  const Session twice = openPath(d / "b");
  test::expectSameBytes(once.truth().codes, twice.truth().codes, "truth");
  test::expectSameBytes(once.cloud().intensity, twice.cloud().intensity, "intensity");
  for (std::size_t i = 0; i < once.pointCount(); ++i) {
    if (once.frames()[once.frameOfPoint(i)].offset == i) continue;  // the stress point
    for (int a = 0; a < 3; ++a) ASSERT_NEAR(once.cloud().xyz[3 * i + a], twice.cloud().xyz[3 * i + a], 1e-5f) << i;
  }
}

TEST(KthLayout, WithoutGtCloudHasNoTruth) {
  TempDir d;
  writeKth(test::handBuiltSession(), d / "kth");
  fs::remove(d / "kth/gt_cloud.pcd");
  const Session back = openPath(d / "kth");
  EXPECT_FALSE(back.hasTruth());
  EXPECT_EQ(back.frames().size(), 6u);
}

TEST(KthLayout, GtCloudOfWrongSizeIsRefused) {
  TempDir d;
  const Session s = test::handBuiltSession();
  writeKth(s, d / "kth");
  fs::remove(d / "kth/pcd/000005.pcd");  // gt_cloud.pcd now holds 12 points more than the scans
  try {
    openPath(d / "kth");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gt_cloud.pcd"), std::string::npos) << e.what();
  }
}

TEST(KthLayout, ScansAreReadInNumericOrder) {
  TempDir d;
  const Session s = test::handBuiltSession(false);
  writeKth(s, d / "kth");
  fs::remove(d / "kth/gt_cloud.pcd");
  // Rename 000000..000005 to 8, 9, 10, 11, 12, 13 with no padding: "10" sorts before "8"
  // by name, after it by number.
  for (int i = 5; i >= 0; --i) {
    char from[32];
    std::snprintf(from, sizeof from, "%06d.pcd", i);
    fs::rename(d / ("kth/pcd/" + std::string(from)), d / ("kth/pcd/" + std::to_string(i + 8) + ".pcd"));
  }
  const Session back = openPath(d / "kth");
  for (std::size_t f = 0; f < s.frames().size(); ++f) EXPECT_EQ(back.frames()[f].count, s.frames()[f].count) << f;
}

}  // namespace
}  // namespace ghostlab::io
