#pragma once
// Hand-built sessions for the render tests: a 4 x 4 x 3.5 m room and points placed where
// the test wants them (sensor frame = world frame, poses taken as given).
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/model/Session.h"

namespace ghostlab::ui::testdata {

struct PlacedPoint {
  Eigen::Vector3f xyz;
  int robot = 0;           // the robot whose frame holds the point
  LabelCode truth = label::kStatic;
};

/// Two robots (red and blue; down laser and stereo), one frame per robot at t = 0 and 1,
/// holding the given points in order of robot.
inline Session placedSession(const std::vector<PlacedPoint>& points) {
  Session s;
  s.name = "placed";
  s.room = Room{};
  for (int r = 0; r < 2; ++r) {
    Robot robot;
    robot.id = r;
    robot.name = r == 0 ? "red" : "blue";
    robot.sensor = r == 0 ? SensorKind::DownLaser : SensorKind::Stereo;
    robot.displayColour = r == 0 ? Rgb8{220, 30, 30} : Rgb8{30, 60, 220};
    s.robots.push_back(robot);
  }
  for (int r = 0; r < 2; ++r) {
    for (double t : {0.0, 1.0}) {
      FrameData fd;
      fd.meta.robot = r;
      fd.meta.stamp = t;
      fd.meta.estimate = Pose2{1.0 + r + t * 0.5, 1.0, 0.0};
      fd.meta.sensorPose = Eigen::Isometry3d::Identity();
      if (t == 0.0)
        for (const PlacedPoint& p : points)
          if (p.robot == r) {
            fd.points.xyz.insert(fd.points.xyz.end(), {p.xyz.x(), p.xyz.y(), p.xyz.z()});
            fd.points.rgb.insert(fd.points.rgb.end(), {200, 100, 50});
            fd.truth.push_back(p.truth);
          }
      s.append(std::move(fd), PoseSource::AsGiven);
    }
  }
  return s;
}

}  // namespace ghostlab::ui::testdata
