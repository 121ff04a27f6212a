#pragma once
// Picking a drawn line with the pointer: the segment nearest a screen point, within a few
// pixels (the Map tab switches a pose-graph constraint off by clicking its line). Plain
// screen-space maths, no UI.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace ghostlab {

struct ScreenSegment {
  Eigen::Vector2f a{0, 0}, b{0, 0};  // pixels
};

/// Distance from p to the segment a-b (to a when the segment is a point).
float distanceToSegment(const Eigen::Vector2f& p, const ScreenSegment& s);

/// Index of the segment nearest p when its distance is at most maxDistance; among equally
/// near segments the lowest index. Nothing within reach: nullopt.
std::optional<std::size_t> nearestSegment(const Eigen::Vector2f& p, const std::vector<ScreenSegment>& segments,
                                          float maxDistance);

}  // namespace ghostlab
