#include <gtest/gtest.h>

#include <fstream>

#include "SessionFixtures.h"
#include "TempDir.h"
#include "io/PcdReader.h"
#include "io/SessionReader.h"
#include "io/SessionWriter.h"

namespace ghostlab::io {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

TEST(SessionRoundTrip, WriteThenReadIsBitForBit) {
  TempDir d;
  Session s = test::handBuiltSession();
  s.robots[0].body.centre = {-0.3f, 0.05f};  // a body off the robot's pose (the KTH layout's robots)
  s.robots[1].hasBody = false;               // a lone sensor
  ASSERT_EQ(s.frames().size(), 6u);
  ASSERT_EQ(s.pointCount(), 5u + 6u + 8u + 9u + 11u + 12u);
  writeSession(s, d / "session");
  EXPECT_TRUE(fs::is_regular_file(d / "session/manifest.json"));
  EXPECT_TRUE(fs::is_regular_file(d / "session/frames/000005.pcd"));
  EXPECT_EQ(fs::file_size(d / "session/labels/truth.label"), 4 * s.pointCount());
  EXPECT_EQ(fs::file_size(d / "session/labels/hand.label"), 4 * s.pointCount());
  const Session back = readSession(d / "session");
  test::expectSameSession(s, back);
}

TEST(SessionRoundTrip, KeepsTheUpAndASensorWithoutABody) {
  TempDir d;
  Session s = test::handBuiltSession();
  s.up = UpConvention::Optical;
  s.robots[1].hasBody = false;
  writeSession(s, d / "session");
  const Session back = readSession(d / "session");
  EXPECT_EQ(back.up, UpConvention::Optical);
  EXPECT_TRUE(back.robots[0].hasBody);
  EXPECT_FALSE(back.robots[1].hasBody);
}

TEST(SessionRoundTrip, KeepsABodyCentredOffTheRobotsPose) {
  TempDir d;
  Session s = test::handBuiltSession();
  s.robots[1].body.centre = {-0.25f, 0.03f};
  writeSession(s, d / "session");
  const Session back = readSession(d / "session");
  EXPECT_TRUE(back.robots[0].body.centre.isZero());
  EXPECT_FLOAT_EQ(back.robots[1].body.centre.x(), -0.25f);
  EXPECT_FLOAT_EQ(back.robots[1].body.centre.y(), 0.03f);
}

TEST(SessionRoundTrip, SecondWriteOfReadSessionIsIdentical) {
  TempDir d;
  const Session s = test::handBuiltSession(false);
  writeSession(s, d / "a");
  const Session back = readSession(d / "a");
  EXPECT_FALSE(back.hasHandLabels());
  writeSession(back, d / "b");
  for (const char* f : {"manifest.json", "frames/000000.pcd", "frames/000003.pcd", "labels/truth.label"}) {
    std::ifstream x(d / "a" / f, std::ios::binary), y(d / "b" / f, std::ios::binary);
    const std::string sx((std::istreambuf_iterator<char>(x)), {}), sy((std::istreambuf_iterator<char>(y)), {});
    EXPECT_EQ(sx, sy) << f;
  }
}

TEST(SessionRoundTrip, FramePcdHoldsSensorFramePointsAndViewpoint) {
  TempDir d;
  const Session s = test::handBuiltSession();
  writeSession(s, d / "s");
  const PointTable t = readPcd(d / "s/frames/000001.pcd");
  const Frame& f = s.frames()[1];
  ASSERT_EQ(t.size(), f.count);
  ASSERT_NE(t.field("rgb"), nullptr);
  ASSERT_NE(t.field("intensity"), nullptr);
  float x;
  std::memcpy(&x, t.data.data() + t.pointStep * 3 + t.field("x")->offset, 4);
  EXPECT_EQ(x, f.localXyz[9]);
  EXPECT_TRUE(t.viewpoint.isApprox(f.meta.sensorPose, 1e-12));
}

TEST(SessionRoundTrip, RewritingReplacesTheWholeDirectory) {
  TempDir d;
  writeSession(test::handBuiltSession(), d / "s");
  Session small;
  small.name = "small";
  small.robots.push_back(Robot{});
  FrameData fd;
  fd.points.xyz = {1, 2, 3};
  small.append(std::move(fd));
  writeSession(small, d / "s");
  EXPECT_FALSE(fs::exists(d / "s/frames/000001.pcd"));
  EXPECT_FALSE(fs::exists(d / "s/labels"));
  const Session back = readSession(d / "s");
  test::expectSameSession(small, back);
  std::size_t entries = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(d.path())) ++entries;
  EXPECT_EQ(entries, 1u);
}

TEST(SessionRoundTrip, ReaderYieldsFramesIncrementallyAsGiven) {
  TempDir d;
  const Session s = test::handBuiltSession();
  writeSession(s, d / "s");
  SessionReader reader(d / "s");
  EXPECT_EQ(reader.frameCountHint(), 6u);
  EXPECT_EQ(reader.pointCountHint(), s.pointCount());
  EXPECT_EQ(reader.robots().size(), 2u);
  FrameData fd;
  PoseSource how = PoseSource::Filter;
  std::size_t frames = 0;
  while (reader.next(fd, how)) {
    EXPECT_EQ(how, PoseSource::AsGiven);
    EXPECT_EQ(fd.points.size(), s.frames()[frames].count);
    EXPECT_EQ(fd.truth.size(), fd.points.size());
    ++frames;
  }
  EXPECT_EQ(frames, 6u);
}

}  // namespace
}  // namespace ghostlab::io
