#pragma once
// A team's session: robots, frames, the fused cloud and its label layers. It grows frame by
// frame (a live team streams in): append() registers the new frame only, in amortised time
// proportional to that frame, never re-fusing what is already there.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/fusion/PoseFilter.h"
#include "core/model/Frame.h"
#include "core/model/FusedCloud.h"
#include "core/model/LabelClasses.h"
#include "core/model/Labels.h"
#include "core/model/Robot.h"
#include "core/model/Room.h"
#include "core/model/WorldUp.h"

namespace ghostlab {

enum class PoseSource {
  Filter,   // run the robot's Kalman filter on odometry (+ measurement) and use its estimate
  AsGiven,  // trust meta.estimate/covariance/sensorPose as they come (a saved session)
};

class Session {
 public:
  std::string name;
  std::vector<Robot> robots;  // robots[i].id == i
  std::optional<Room> room;   // known for simulated teams
  /// Which way is up in the world frame: the source's convention (io finds it), or what
  /// the user set (--up, View > Up).
  UpConvention up = UpConvention::ZUp;
  /// What the source noticed while it was read, one line each, for the user (a log cut
  /// short, frames missed before a log began, a sensor mount nobody published).
  std::vector<std::string> importNotes;

  /// Registers one frame into the fused cloud; returns its index.
  /// Throws std::invalid_argument for a robot index out of range or a truth layer of the
  /// wrong length.
  std::size_t append(FrameData&& frame, PoseSource source = PoseSource::Filter);
  /// Pre-sizes the storage when the total is known, so appends never reallocate.
  void reserve(std::size_t frames, std::size_t points);

  const std::vector<Frame>& frames() const { return frames_; }
  const FusedCloud& cloud() const { return cloud_; }
  std::size_t pointCount() const { return cloud_.size(); }

  /// True once a frame brought its own colours (rgb): the others' points are grey.
  bool hasColour() const { return hasColour_; }
  /// True when some point's intensity differs from another's (a stored intensity that is
  /// 0 everywhere, or one value everywhere, says nothing).
  bool intensityVaries() const;

  /// The label classes (ghostlab --classes FILE, else the built-in set): names, ids in
  /// label files, colours and keys.
  const LabelClasses& classes() const { return classes_; }
  /// Takes another class set. The hand labels are recoded (recodeLabels) so every point
  /// keeps the id it was read with (files are read with the built-in set first); the truth,
  /// made by the simulator or GhostLab, holds roles (unknown, static, ghost of r) and stays.
  void setClasses(LabelClasses classes);

  bool hasTruth() const { return hasTruth_; }
  const LabelLayer& truth() const { return truth_; }
  /// Replaces the truth layer (one code per fused point).
  void setTruth(LabelLayer layer);

  bool hasHandLabels() const { return hasHand_; }
  const LabelLayer& handLabels() const { return hand_; }
  /// The hand-label layer, created (all unknown) on first use.
  LabelLayer& editHandLabels();
  void setHandLabels(LabelLayer layer);

  const Robot& robotOfFrame(std::size_t frame) const { return robots.at(std::size_t(frames_.at(frame).meta.robot)); }
  /// The frame holding fused point `point` (< pointCount()): a binary search over the
  /// frames' ranges (the cloud keeps no per-point frame index).
  std::size_t frameOfPoint(std::size_t point) const;
  const Robot& robotOfPoint(std::size_t point) const { return robotOfFrame(frameOfPoint(point)); }

  /// Moves one frame to a new estimate and re-registers its points from the sensor frame.
  void setFramePose(std::size_t frame, const Pose2& estimate, const Eigen::Matrix3d& covariance);
  /// World pose of robot r's body at time t from its frames' estimates (linear
  /// interpolation between the frames around t; clamped at the ends). False if r has none.
  bool estimatedPoseAt(int robot, double t, Pose2& out) const;
  /// Same from the true poses (simulated data).
  bool truePoseAt(int robot, double t, Pose2& out) const;
  /// Session time span covered by its frames.
  double startTime() const;
  double endTime() const;

 private:
  void registerPoints(const Frame& f, std::size_t firstPoint);
  bool poseAt(int robot, double t, bool truth, Pose2& out) const;

  std::vector<Frame> frames_;
  FusedCloud cloud_;
  LabelLayer truth_, hand_;
  LabelClasses classes_ = LabelClasses::builtIn();
  bool hasTruth_ = false, hasHand_ = false, hasColour_ = false;
  std::vector<PoseFilter> filters_;          // one per robot
  std::vector<std::optional<Pose2>> lastOdom_;  // last odometry seen per robot
  std::vector<std::vector<std::size_t>> framesOfRobot_;
};

}  // namespace ghostlab
