#pragma once
// The room of a scenario as solid boxes: obstacles expanded (a table becomes a top and four
// legs), each with its look, and the plain Room the session keeps.
#include <string>
#include <vector>

#include "core/model/Room.h"
#include "core/sim/Scenario.h"

namespace ghostlab::sim {

struct StaticBox {
  std::string name;
  Eigen::AlignedBox3d box;
  SurfaceLook look;
};

std::vector<StaticBox> obstacleBoxes(const RoomSpec& room);
/// Room with the expanded obstacle boxes (colour = the look's base colour).
Room toRoom(const RoomSpec& room);

}  // namespace ghostlab::sim
