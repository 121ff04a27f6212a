#include "core/sim/TrackPath.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ghostlab::sim {


TrackPath TrackPath::oval(const Eigen::Vector2d& c, const Eigen::Vector2d& r, int samples) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= samples; ++i) {
    const double p = 2 * M_PI * i / samples;
    pts.emplace_back(c.x() + r.x() * std::cos(p), c.y() + r.y() * std::sin(p));
  }
  TrackPath t = polyline(pts);
  t.closed_ = true;
  return t;
}

TrackPath TrackPath::figure8(const Eigen::Vector2d& c, const Eigen::Vector2d& r, int samples) {
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i <= samples; ++i) {
    const double p = 2 * M_PI * i / samples;
    pts.emplace_back(c.x() + r.x() * std::sin(p), c.y() + r.y() * std::sin(2 * p));
  }
  TrackPath t = polyline(pts);
  t.closed_ = true;
  return t;
}

TrackPath TrackPath::polyline(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 2) throw std::invalid_argument("a track needs at least two points");
  TrackPath t;
  t.pts_ = points;
  t.cum_.assign(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
    t.cum_[i] = t.cum_[i - 1] + (points[i] - points[i - 1]).norm();
  if (t.length() <= 0) throw std::invalid_argument("a track needs a positive length");
  return t;
}

Pose2 TrackPath::poseAt(double s) const {
  const double L = length();
  if (closed_) {
    s = std::fmod(s, L);
    if (s < 0) s += L;
  } else {
    s = std::clamp(s, 0.0, L);
  }
  // Segment i runs from vertex i to i + 1; skip zero-length ones.
  std::size_t i = std::size_t(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin());
  i = i == 0 ? 0 : i - 1;
  if (i >= pts_.size() - 1) i = pts_.size() - 2;
  while (i + 1 < pts_.size() - 1 && cum_[i + 1] - cum_[i] <= 0) ++i;
  const double segLen = cum_[i + 1] - cum_[i];
  const Eigen::Vector2d a = pts_[i], b = pts_[i + 1];
  const double w = segLen > 0 ? std::clamp((s - cum_[i]) / segLen, 0.0, 1.0) : 0.0;
  const Eigen::Vector2d p = a + w * (b - a);
  return {p.x(), p.y(), std::atan2(b.y() - a.y(), b.x() - a.x())};
}

}  // namespace ghostlab::sim
