#pragma once
// What a sensor model needs to take one frame: the scene, where every robot is at that
// moment, which robot carries the sensor, and the sensor's true pose in the world.
#include <Eigen/Geometry>
#include <random>

#include "core/model/Frame.h"
#include "core/model/Labels.h"
#include "core/sim/RayScene.h"

namespace ghostlab::sim {

struct ScanContext {
  const RayScene& scene;
  const RobotPlacement* placements;  // one per robot
  int self;                          // the robot carrying the sensor
  Eigen::Isometry3d sensorPose;      // true sensor pose in the world
  double stamp = 0;                  // time of the frame (s): moving sensor units follow it
};

/// Ground truth of a return: a ghost of the robot it struck, or static.
inline LabelCode labelOf(const RayHit& h) {
  return h.onRobot() ? label::ghostOf(h.index) : label::kStatic;
}

/// Appends one point (sensor frame) with its truth label.
inline void appendPoint(FrameData& out, const Eigen::Vector3d& p, LabelCode code) {
  out.points.xyz.push_back(float(p.x()));
  out.points.xyz.push_back(float(p.y()));
  out.points.xyz.push_back(float(p.z()));
  out.truth.push_back(code);
}

}  // namespace ghostlab::sim
