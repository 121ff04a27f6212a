#pragma once
// The map server's pose filter (seed 1, Sec. 2): an extended Kalman filter on the planar
// pose (x, y, theta) of one robot. Prediction follows the odometry increment with noise
// growing with the distance and angle travelled; an absolute pose measurement, when a frame
// carries one, corrects it.
#include <Eigen/Core>

#include "core/model/Pose2.h"

namespace ghostlab {

struct PoseFilterParams {
  // Odometry noise, as standard deviations per unit of motion (the usual
  // alpha-style motion model): translation per metre, rotation per radian, rotation
  // per metre and a floor so the covariance never collapses.
  double transPerMetre = 0.05;
  double rotPerRadian = 0.05;
  double rotPerMetre = 0.02;  // rad of heading uncertainty per metre driven
  double minTransStd = 1e-4;
  double minRotStd = 1e-4;
};

class PoseFilter {
 public:
  explicit PoseFilter(PoseFilterParams p = {}) : params_(p) {}

  /// Starts at a known pose (covariance may be zero).
  void reset(const Pose2& pose, const Eigen::Matrix3d& cov);
  bool initialised() const { return initialised_; }

  /// Moves by the odometry increment between two consecutive odometry readings.
  void predict(const Pose2& odomPrev, const Pose2& odomNow);
  /// Fuses an absolute pose measurement with covariance R.
  void update(const Pose2& z, const Eigen::Matrix3d& R);

  const Pose2& pose() const { return pose_; }
  const Eigen::Matrix3d& covariance() const { return cov_; }

 private:
  PoseFilterParams params_;
  Pose2 pose_;
  Eigen::Matrix3d cov_ = Eigen::Matrix3d::Zero();
  bool initialised_ = false;
};

}  // namespace ghostlab
