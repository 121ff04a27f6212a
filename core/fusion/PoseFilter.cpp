#include "core/fusion/PoseFilter.h"

#include <algorithm>
#include <cmath>

namespace ghostlab {

void PoseFilter::reset(const Pose2& pose, const Eigen::Matrix3d& cov) {
  pose_ = pose;
  cov_ = cov;
  initialised_ = true;
}

void PoseFilter::predict(const Pose2& odomPrev, const Pose2& odomNow) {
  const Pose2 u = odomPrev.between(odomNow);  // increment in the previous body frame
  const double c = std::cos(pose_.theta), s = std::sin(pose_.theta);
  // Jacobians of f(x, u) = x (+) u with respect to the state and to the increment.
  Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
  F(0, 2) = -s * u.x - c * u.y;
  F(1, 2) = c * u.x - s * u.y;
  Eigen::Matrix3d G;
  G << c, -s, 0, s, c, 0, 0, 0, 1;
  const double dist = std::hypot(u.x, u.y);
  const double st = std::max(params_.minTransStd, params_.transPerMetre * dist);
  const double sr = std::max(params_.minRotStd,
                             params_.rotPerRadian * std::abs(u.theta) + params_.rotPerMetre * dist);
  const Eigen::Vector3d q(st * st, st * st, sr * sr);
  pose_ = pose_.compose(u);
  cov_ = F * cov_ * F.transpose() + G * q.asDiagonal() * G.transpose();
}

void PoseFilter::update(const Pose2& z, const Eigen::Matrix3d& R) {
  Eigen::Vector3d innov(z.x - pose_.x, z.y - pose_.y, Pose2::wrapAngle(z.theta - pose_.theta));
  const Eigen::Matrix3d S = cov_ + R;
  const Eigen::Matrix3d K = cov_ * S.inverse();
  const Eigen::Vector3d dx = K * innov;
  pose_.x += dx.x();
  pose_.y += dx.y();
  pose_.theta = Pose2::wrapAngle(pose_.theta + dx.z());
  // Joseph form keeps the covariance symmetric and positive.
  const Eigen::Matrix3d IK = Eigen::Matrix3d::Identity() - K;
  cov_ = IK * cov_ * IK.transpose() + K * R * K.transpose();
}

}  // namespace ghostlab
