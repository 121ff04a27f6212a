#pragma once
// The site a team maps, when known (simulated sessions): used for context and checks.
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/model/Robot.h"

namespace ghostlab {

struct Obstacle {
  std::string name;                // "table", "box", "pillar"
  Eigen::AlignedBox3f box;         // axis-aligned extent (m)
  Rgb8 colour{150, 120, 90};
};

struct Room {
  Eigen::Vector3f size{4.0f, 4.0f, 3.5f};  // x, y extent from the origin corner; ceiling height
  std::vector<Obstacle> obstacles;
  Eigen::AlignedBox3f bounds() const {
    return Eigen::AlignedBox3f(Eigen::Vector3f::Zero(), size);
  }
};

}  // namespace ghostlab
