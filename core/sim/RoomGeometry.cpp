#include "core/sim/RoomGeometry.h"

namespace ghostlab::sim {

std::vector<StaticBox> obstacleBoxes(const RoomSpec& room) {
  std::vector<StaticBox> out;
  for (const ObstacleSpec& o : room.obstacles) {
    const Eigen::AlignedBox3d b = o.box.cast<double>();
    if (o.shape == ObstacleSpec::Shape::Box) {
      out.push_back({o.name, b, o.look});
      continue;
    }
    // Table: a top slab over the whole footprint and four square legs in the corners.
    const double top = o.tableTop, leg = o.tableLeg;
    const Eigen::Vector3d lo = b.min(), hi = b.max();
    out.push_back({o.name, Eigen::AlignedBox3d(Eigen::Vector3d(lo.x(), lo.y(), hi.z() - top), hi),
                   o.look});
    for (int i = 0; i < 4; ++i) {
      const double x0 = (i & 1) ? hi.x() - leg : lo.x();
      const double y0 = (i & 2) ? hi.y() - leg : lo.y();
      out.push_back({o.name,
                     Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, lo.z()),
                                         Eigen::Vector3d(x0 + leg, y0 + leg, hi.z() - top)),
                     o.look});
    }
  }
  return out;
}

Room toRoom(const RoomSpec& spec) {
  Room room;
  room.size = spec.size;
  for (const StaticBox& b : obstacleBoxes(spec))
    room.obstacles.push_back({b.name, b.box.cast<float>(), b.look.colour});
  return room;
}

}  // namespace ghostlab::sim
