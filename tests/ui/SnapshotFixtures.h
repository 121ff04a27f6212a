#pragma once
// Clouds the snapshot cases open that GhostLab did not make: written by PCL's own writers
// the way other tools write them, once per build (tests/snapshots/cases.txt names them as
// @FIXTURES@/...).
//   depth-camera.pcd  an organized 160x120 cloud in a depth camera's optical frame (z
//                     forward, y down), identity VIEWPOINT, NaN where a pixel saw nothing
//                     (the open ceiling, beyond 4 m), packed rgba, binary_compressed:
//                     a tiled floor, two walls, a red ball and a green box on the floor.
//   lone.ply          an unorganized z-up cloud (x y z, binary PLY): a floor, a wall and
//                     a table, no colour, no intensity.
//   kth-one/          the KTH DynamicMap layout, one sensor moving through a 4 x 4 m room
//                     (pcd/NNNNNN.pcd: world x y z intensity, sensor pose in VIEWPOINT) and
//                     gt_cloud.pcd marking the points on a team-mate's box as dynamic.
#include <filesystem>

namespace ghostlab::ui::snapshot {

/// The folder holding the fixtures, written on first use (atomically: concurrent test
/// processes may ask at once).
std::filesystem::path snapshotFixtures(const std::filesystem::path& buildDir);

}  // namespace ghostlab::ui::snapshot
