#pragma once
// The OctoMap peer of the occupancy rows: the session's first frames, up to `maxPoints`
// points, inserted as scans from their sensor origins into an OcTree of `voxel` metres
// (OctoMap at about 0.1 M points/s would take many seconds on a whole 2 M-point cloud).
// Returns the points inserted. Included only by the bench files that measure it.
#include <cstddef>

#include <octomap/octomap.h>

#include "core/model/Session.h"

namespace ghostlab::bench {

inline std::size_t insertIntoOctoMap(const Session& s, double voxel, std::size_t maxPoints, std::size_t& treeSize) {
  octomap::OcTree tree(voxel);
  std::size_t points = 0;
  for (const Frame& f : s.frames()) {
    if (points >= maxPoints) break;
    octomap::Pointcloud pc;
    for (std::size_t i = f.offset; i < f.offset + f.count; ++i)
      pc.push_back(s.cloud().xyz[3 * i], s.cloud().xyz[3 * i + 1], s.cloud().xyz[3 * i + 2]);
    const Eigen::Vector3d o = f.meta.sensorPose.translation();
    tree.insertPointCloud(pc, octomap::point3d(float(o.x()), float(o.y()), float(o.z())));
    points += f.count;
  }
  treeSize = tree.size();
  return points;
}

}  // namespace ghostlab::bench
