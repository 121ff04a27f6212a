// Camera presets as plain geometry: parsing --view, framing the room, the robot's sensor view.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/ui/RenderTestSession.h"
#include "ui/scene/CameraPose.h"

namespace ghostlab::ui {
namespace {

TEST(RenderCamera, PresetsTurnWithTheWorldsUp) {
  // A depth camera's optical frame: up is -y, the front view looks along +z (from the
  // sensor's side), the top view looks down +y with +z (away from the sensor) at the top.
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-2, -1.5, 0.5), Eigen::Vector3d(2, 0.8, 4));
  const CameraPose front = framePreset(ViewPreset::Front, box, 4.0 / 3.0, 30, UpConvention::Optical);
  EXPECT_NEAR((front.focalPoint - front.position).normalized().dot(Eigen::Vector3d(0, 0, 1)), 1, 1e-9);
  EXPECT_NEAR(front.viewUp.dot(Eigen::Vector3d(0, -1, 0)), 1, 1e-9);
  const CameraPose top = framePreset(ViewPreset::Top, box, 4.0 / 3.0, 30, UpConvention::Optical);
  EXPECT_NEAR((top.focalPoint - top.position).normalized().dot(Eigen::Vector3d(0, 1, 0)), 1, 1e-9);
  EXPECT_NEAR(top.viewUp.dot(Eigen::Vector3d(0, 0, 1)), 1, 1e-9);
  const CameraPose side = framePreset(ViewPreset::Side, box, 4.0 / 3.0, 30, UpConvention::Optical);
  EXPECT_NEAR((side.focalPoint - side.position).normalized().dot(Eigen::Vector3d(-1, 0, 0)), 1, 1e-9);
  EXPECT_NEAR(side.viewUp.dot(Eigen::Vector3d(0, -1, 0)), 1, 1e-9);
}

TEST(RenderCamera, ALoneCamerasCloudOpensFromItsSensorAndItsSensorViewLooksAlongItsAxis) {
  Session s;
  Robot r;
  r.hasBody = false;
  s.robots.push_back(r);
  FrameData fd;
  fd.points.xyz = {0, 0, 2, 1, 0.5f, 3};
  fd.meta.sensorPose = Eigen::Isometry3d::Identity();
  fd.meta.sensorPose.translation() = Eigen::Vector3d(0.1, 0.2, 0.3);
  s.append(std::move(fd), PoseSource::AsGiven);
  EXPECT_EQ(firstLookView(s).preset, ViewPreset::Iso);  // z up: the robot teams' iso view
  s.up = UpConvention::Optical;
  EXPECT_EQ(firstLookView(s).preset, ViewPreset::Front);
  const CameraPose c = robotSensorView(s, 0, 0);
  EXPECT_TRUE(c.position.isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_NEAR((c.focalPoint - c.position).normalized().dot(Eigen::Vector3d(0, 0, 1)), 1, 1e-9);
  EXPECT_NEAR(c.viewUp.dot(Eigen::Vector3d(0, -1, 0)), 1, 1e-9);
}

TEST(RenderCamera, ParsesEveryViewForm) {
  EXPECT_EQ(parseViewSpec("top").preset, ViewPreset::Top);
  EXPECT_EQ(parseViewSpec("front").preset, ViewPreset::Front);
  EXPECT_EQ(parseViewSpec("side").preset, ViewPreset::Side);
  EXPECT_EQ(parseViewSpec("iso").preset, ViewPreset::Iso);
  const ViewSpec r = parseViewSpec("robot:1@2.5");
  EXPECT_EQ(r.preset, ViewPreset::Robot);
  EXPECT_EQ(r.robot, 1);
  EXPECT_DOUBLE_EQ(r.time, 2.5);
  EXPECT_EQ(toString(r), "robot:1@2.5");
  for (const char* bad : {"", "Top", "robot:", "robot:1", "robot:x@1", "robot:1@", "robot:1@2s", "robot:-1@0"})
    EXPECT_THROW(parseViewSpec(bad), std::invalid_argument) << bad;
}

/// Half-angles (vertical, horizontal) at which the camera sees point p, in degrees.
std::pair<double, double> viewAngles(const CameraPose& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d fwd = (c.focalPoint - c.position).normalized();
  const Eigen::Vector3d up = c.viewUp.normalized(), right = fwd.cross(up);
  const Eigen::Vector3d v = p - c.position;
  const double depth = v.dot(fwd);
  return {std::atan2(std::abs(v.dot(up)), depth) * 180 / M_PI, std::atan2(std::abs(v.dot(right)), depth) * 180 / M_PI};
}

TEST(RenderCamera, PresetsLookAlongTheirAxisAndFitEveryCornerOfTheBox) {
  const Eigen::AlignedBox3d room(Eigen::Vector3d::Zero(), Eigen::Vector3d(4, 4, 3.5));
  const double aspect = 4.0 / 3.0;
  const struct {
    ViewPreset preset;
    Eigen::Vector3d look;
  } presets[] = {{ViewPreset::Top, {0, 0, -1}},
                 {ViewPreset::Front, {0, 1, 0}},
                 {ViewPreset::Side, {-1, 0, 0}},
                 {ViewPreset::Iso, Eigen::Vector3d(1, 1, -1).normalized()}};
  for (const auto& p : presets) {
    const CameraPose c = framePreset(p.preset, room, aspect, 30);
    EXPECT_NEAR((c.focalPoint - room.center()).norm(), 0, 1e-9);
    EXPECT_NEAR((c.focalPoint - c.position).normalized().dot(p.look), 1, 1e-9);
    EXPECT_NEAR(c.viewUp.dot(c.focalPoint - c.position), 0, 1e-9);  // orthogonal up
    double tightest = 0;
    for (int k = 0; k < 8; ++k) {
      const auto [v, h] = viewAngles(c, room.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)));
      const double hHalf = std::atan(std::tan(15 * M_PI / 180) * aspect) * 180 / M_PI;
      EXPECT_LE(v, 15.0 + 1e-9);
      EXPECT_LE(h, hHalf + 1e-9);
      tightest = std::max({tightest, v / 15.0, h / hHalf});
    }
    EXPECT_GT(tightest, 0.85);  // fitted, not merely somewhere far away
  }
}

TEST(RenderCamera, RobotViewSitsAtTheSensorAndLooksAlongItsXAxis) {
  Session s = testdata::placedSession({});
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
  mount.translation() = Eigen::Vector3d(0.1, 0, 0.4);
  s.robots[1].mount = mount;
  // Robot 1's estimate: (2, 1, 0) at t = 0 and (2.5, 1, 0) at t = 1; t = 0.5 interpolates.
  const CameraPose c = cameraFor(s, parseViewSpec("robot:1@0.5"), 1.0);
  EXPECT_NEAR((c.position - Eigen::Vector3d(2.35, 1, 0.4)).norm(), 0, 1e-9);
  EXPECT_NEAR((c.focalPoint - c.position - Eigen::Vector3d(1, 0, 0)).norm(), 0, 1e-9);
  EXPECT_NEAR((c.viewUp - Eigen::Vector3d(0, 0, 1)).norm(), 0, 1e-9);
  EXPECT_THROW(cameraFor(s, parseViewSpec("robot:2@0"), 1.0), std::invalid_argument);
}

TEST(RenderCamera, FocusKeepsTheDirectionAndFramesTheBox) {
  const Eigen::AlignedBox3d room(Eigen::Vector3d::Zero(), Eigen::Vector3d(4, 4, 3.5));
  const CameraPose from = framePreset(ViewPreset::Iso, room, 1.0);
  const Eigen::AlignedBox3d box(Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(1.5, 1.5, 0.5));
  const CameraPose c = focusOn(from, box, 1.0);
  EXPECT_NEAR((c.focalPoint - box.center()).norm(), 0, 1e-9);
  EXPECT_NEAR((c.position - c.focalPoint).normalized().dot((from.position - from.focalPoint).normalized()), 1, 1e-9);
  EXPECT_LT((c.position - c.focalPoint).norm(), (from.position - from.focalPoint).norm() / 4);
}

}  // namespace
}  // namespace ghostlab::ui
