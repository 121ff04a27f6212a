#pragma once
// A small hand-built team session for the GUI tests: two robots, frames at t = 0, 1, 2, 3,
// each holding a 10 x 10 grid of floor points (static) and 5 points on the other robot
// (ghosts of it). 8 frames x 105 points = 840 points, 40 of them ghosts.
#include "core/model/Session.h"
#include "ui/app/Viewer.h"

namespace ghostlab::ui::guitest {

inline Session teamSession() {
  Session s;
  s.name = "gui-test";
  s.room = Room{};
  for (int r = 0; r < 2; ++r) {
    Robot robot;
    robot.id = r;
    robot.name = r == 0 ? "red" : "blue";
    robot.sensor = r == 0 ? SensorKind::DownLaser : SensorKind::UpLaser;
    robot.displayColour = r == 0 ? Rgb8{220, 30, 30} : Rgb8{30, 60, 220};
    s.robots.push_back(robot);
  }
  for (int t = 0; t < 4; ++t)
    for (int r = 0; r < 2; ++r) {
      FrameData fd;
      fd.meta.robot = r;
      fd.meta.stamp = t;
      fd.meta.estimate = Pose2{1.0 + r * 2.0, 1.0 + 0.5 * t, 0.0};
      fd.meta.truth = fd.meta.estimate;
      fd.meta.sensorPose = Eigen::Isometry3d::Identity();
      for (int i = 0; i < 10; ++i)
        for (int j = 0; j < 10; ++j) {
          fd.points.xyz.insert(fd.points.xyz.end(), {0.4f * float(i) + 0.2f * float(r), 0.4f * float(j) + 0.1f * float(t), 0.0f});
          fd.truth.push_back(label::kStatic);
        }
      const int other = 1 - r;
      for (int k = 0; k < 5; ++k) {
        fd.points.xyz.insert(fd.points.xyz.end(), {1.0f + 2.0f * float(other), 1.0f + 0.5f * float(t), 0.1f + 0.05f * float(k)});
        fd.truth.push_back(label::ghostOf(other));
      }
      s.append(std::move(fd), PoseSource::AsGiven);
    }
  return s;
}

/// A Viewer's options for the tests: every source opens teamSession(), jobs run in the
/// calling thread, no recent-files file is read or written.
inline ViewerOptions teamViewerOptions() {
  ViewerOptions o;
  o.loader = [](const std::string&, Progress&) { return teamSession(); };
  o.recentFile = "-";
  o.synchronousJobs = true;
  return o;
}

}  // namespace ghostlab::ui::guitest
