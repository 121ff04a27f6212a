#include "core/select/SegmentPick.h"

#include <algorithm>

namespace ghostlab {

float distanceToSegment(const Eigen::Vector2f& p, const ScreenSegment& s) {
  const Eigen::Vector2f d = s.b - s.a;
  const float len2 = d.squaredNorm();
  const float t = len2 > 0 ? std::clamp((p - s.a).dot(d) / len2, 0.0f, 1.0f) : 0.0f;
  return (p - (s.a + t * d)).norm();
}

std::optional<std::size_t> nearestSegment(const Eigen::Vector2f& p, const std::vector<ScreenSegment>& segments,
                                          float maxDistance) {
  std::optional<std::size_t> best;
  float bestDistance = maxDistance;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const float d = distanceToSegment(p, segments[i]);
    if (d < bestDistance || (d == bestDistance && !best)) {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}

}  // namespace ghostlab
