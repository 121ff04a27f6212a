#pragma once
// Planar robot pose (x, y, heading) and its lift to a 3-D rigid transform.
#include <Eigen/Geometry>
#include <cmath>

namespace ghostlab {

struct Pose2 {
  double x = 0, y = 0, theta = 0;  // metres, metres, radians (counter-clockwise from +x)

  Eigen::Isometry3d toIsometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(x, y, 0);
    t.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return t;
  }
  /// Compose: this * d (d expressed in this pose's frame), as odometry increments are.
  Pose2 compose(const Pose2& d) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * d.x - s * d.y, y + s * d.x + c * d.y, wrapAngle(theta + d.theta)};
  }
  /// The increment d with this.compose(d) == other.
  Pose2 between(const Pose2& other) const {
    const double c = std::cos(theta), s = std::sin(theta);
    const double dx = other.x - x, dy = other.y - y;
    return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(other.theta - theta)};
  }
  double distanceTo(const Pose2& o) const { return std::hypot(o.x - x, o.y - y); }

  static double wrapAngle(double a) {
    a = std::fmod(a + M_PI, 2 * M_PI);
    if (a < 0) a += 2 * M_PI;
    return a - M_PI;
  }
  /// Planar projection of a 3-D pose (heading = yaw of the x axis).
  static Pose2 fromIsometry(const Eigen::Isometry3d& t) {
    const Eigen::Vector3d ax = t.linear().col(0);
    return {t.translation().x(), t.translation().y(), std::atan2(ax.y(), ax.x())};
  }
};

}  // namespace ghostlab
