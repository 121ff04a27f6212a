// A shown session with no room (a PCD, a benchmark folder) keeps the bounds its presets
// frame (ui/scene/SceneBounds): a view change reads no point, a live intake reads only its
// new points, and the box is always the one sceneBounds scans for, bit for bit.
#include <gtest/gtest.h>

#include "tests/ui/GuiTestSession.h"
#include "ui/scene/CameraPose.h"
#include "ui/scene/Scene.h"
#include "ui/scene/SceneBounds.h"

namespace ghostlab::ui {
namespace {

Session roomless() {
  Session s = guitest::teamSession();
  s.room.reset();  // as a PCD or a benchmark-layout folder: the cloud's bounds are framed
  return s;
}

void expectSameBox(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
  EXPECT_EQ(a.min(), b.min());
  EXPECT_EQ(a.max(), b.max());
}

FrameData farFrame() {  // 7 points of robot 1 beyond every point so far
  FrameData fd;
  fd.meta.robot = 1;
  fd.meta.stamp = 4;
  fd.meta.estimate = Pose2{5.0, 6.0, 0.0};
  fd.meta.sensorPose = Eigen::Isometry3d::Identity();
  for (int k = 0; k < 7; ++k) fd.points.xyz.insert(fd.points.xyz.end(), {9.0f + float(k), -3.0f, 2.5f});
  fd.truth.assign(7, label::kStatic);
  return fd;
}

TEST(SceneBounds, ViewsReadNoPointAndAnIntakeOnlyItsNewOnes) {
  Session s = roomless();
  Scene scene(s);
  const std::size_t n = s.pointCount();
  for (const char* v : {"iso", "top", "front", "side", "iso"}) scene.setView(parseViewSpec(v));
  scene.camera();
  expectSameBox(scene.sceneBounds(), sceneBounds(s));
  EXPECT_EQ(scene.boundsPointsRead(), n);  // read once, for the first view

  s.append(farFrame(), PoseSource::AsGiven);  // a live intake
  scene.refreshPoints();
  scene.setView(parseViewSpec("top"));
  scene.setView(parseViewSpec("iso"));
  EXPECT_EQ(scene.boundsPointsRead(), n + 7);
  expectSameBox(scene.sceneBounds(), sceneBounds(s));
  EXPECT_EQ(scene.sceneBounds().max().x(), 15.0);  // the new points are framed

  // Points that move in place (a localization applied) are read again.
  s.setFramePose(s.frames().size() - 1, Pose2{5.0, 6.0, 0.0}, Eigen::Matrix3d::Identity() * 1e-4);
  scene.pointsMoved();
  scene.setView(parseViewSpec("front"));
  EXPECT_EQ(scene.boundsPointsRead(), 2 * (n + 7));
  expectSameBox(scene.sceneBounds(), sceneBounds(s));
}

// A session shown with what a job prepared (its bounds among them) is framed without
// reading a point on the UI thread.
TEST(SceneBounds, APreparedSessionIsFramedFromItsPreparedBounds) {
  Session s = roomless();
  Scene scene(s);
  const std::size_t before = scene.boundsPointsRead();
  scene.setSession(s, prepareScene(s, ColourMode::TruthGhosts));
  scene.setView(parseViewSpec("top"));
  EXPECT_EQ(scene.boundsPointsRead(), before);
  expectSameBox(scene.sceneBounds(), sceneBounds(s));
}

TEST(SceneBounds, AnotherSessionOrARoomIsNotTakenForTheLastOne) {
  Session a = roomless(), b = roomless();
  b.append(farFrame(), PoseSource::AsGiven);
  SceneBounds kept;
  expectSameBox(kept.of(a), sceneBounds(a));
  expectSameBox(kept.of(b), sceneBounds(b));
  expectSameBox(kept.of(a), sceneBounds(a));
  EXPECT_EQ(kept.pointsRead(), 2 * a.pointCount() + b.pointCount());
  const Session room = guitest::teamSession();
  expectSameBox(kept.of(room), room.room->bounds().cast<double>());
  const Session empty;
  expectSameBox(kept.of(empty), sceneBounds(empty));
}

}  // namespace
}  // namespace ghostlab::ui
