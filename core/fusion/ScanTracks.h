#pragma once
// Which scans of a log belong to one robot, when the log names no robots (the KTH DynamicMap
// layout, a folder of PCDs): one sensor pose per scan, in recording order, and tracks that
// cannot jump. A robot's sensor moves a little from one of its scans to the next (speed x
// frame interval, a few tens of cm at most) and keeps its mount: the same height above the
// floor and the same tilt (the direction of gravity in the sensor frame) on a ground robot.
// Team-mates' scans interleave in the log, so each scan goes to the track whose predicted
// pose it fits best:
//   cost = (d_xy / posScale)^2 + (d_z / heightScale)^2 + (tilt / tiltScale)^2
//        + (d_heading / headingScale)^2
// with d_xy against the track's constant-velocity prediction at that scan's index; a scan
// that fits no track within `gate` starts a new track. Tracks of fewer than `minScans` scans
// are then merged into the track that fits their first scan best (or kept, when none does).
// The result is deterministic (scan order only).
#include <Eigen/Geometry>
#include <vector>

namespace ghostlab {

struct ScanTrackParams {
  double posScale = 0.35;      // m: a robot's largest move between its own scans (order of)
  double heightScale = 0.04;   // m
  double tiltScaleDeg = 3.0;   // deg
  double headingScaleDeg = 180.0;  // weak: a robot may turn on the spot between scans
  double gate = 9.0;           // cost above which a scan starts a new track
  int minScans = 3;
};

struct ScanTracks {
  std::vector<int> robotOfScan;  // 0..robots-1, numbered in order of first scan
  int robots = 0;
};

ScanTracks inferScanTracks(const std::vector<Eigen::Isometry3d>& sensorPoses, const ScanTrackParams& params = {});

/// A user's correction of an assignment: the scans first..last (inclusive, clamped to the
/// log) that robot `from` took are given to robot `to` (an existing robot, or one past the
/// last for a new one); then the robots are renumbered 0.. in order of their first scan, so
/// a robot left with no scans goes and the ids stay dense (as inferScanTracks numbers them).
std::vector<int> reassignScans(std::vector<int> robotOfScan, int from, std::size_t first, std::size_t last, int to);

/// Share of scans whose inferred robot is the true robot, after matching inferred to true
/// robots one to one, largest overlaps first (1 for an empty log).
double trackAgreement(const std::vector<int>& inferred, const std::vector<int>& truth);

}  // namespace ghostlab
