#pragma once
// A robot's track as a path parametrised by arc length: the oval (an ellipse), the
// figure-8 (a lemniscate of Gerono) or a waypoint polyline. The robot faces along the path.
#include <Eigen/Core>
#include <vector>

#include "core/model/Pose2.h"

namespace ghostlab::sim {

class TrackPath {
 public:
  /// Ellipse (cx + a cos p, cy + b sin p), counter-clockwise, starting at (cx + a, cy).
  static TrackPath oval(const Eigen::Vector2d& centre, const Eigen::Vector2d& radii, int samples = 4096);
  /// (cx + a sin p, cy + b sin 2p): two lobes left and right of the centre, crossing at it;
  /// starts at the centre.
  static TrackPath figure8(const Eigen::Vector2d& centre, const Eigen::Vector2d& radii, int samples = 4096);
  /// Open polyline through the points (at least two).
  static TrackPath polyline(const std::vector<Eigen::Vector2d>& points);

  double length() const { return cum_.back(); }
  bool closed() const { return closed_; }
  /// Pose at arc length s (wrapped on closed paths, clamped on open ones). At a vertex the
  /// heading is that of the segment leaving it (the last segment's at the end).
  Pose2 poseAt(double s) const;
  /// Arc length of vertex i.
  double vertexArc(std::size_t i) const { return cum_.at(i); }
  std::size_t vertexCount() const { return pts_.size(); }

 private:
  std::vector<Eigen::Vector2d> pts_;
  std::vector<double> cum_;
  bool closed_ = false;
};

}  // namespace ghostlab::sim
