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
// Robots of one mount driving abreast at one speed can fit one track that steps sideways from
// one to the next at every scan; such a track's scans are far apart at lag 1 and close at some
// lag P <= splitMaxLag (every P-th scan is one robot's), and it is split by scan position mod P
// (which assumes the P robots keep their turn in the log while abreast).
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
  // A track whose scans step more than splitMinStep (m, median) from one to the next but
  // less than splitRatio of that at some lag 2..splitMaxLag is that many robots abreast.
  double splitMinStep = 0.15;
  double splitRatio = 0.3;
  int splitMaxLag = 6;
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
