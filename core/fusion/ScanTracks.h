#pragma once
// Which scans of a log belong to one robot, when the log names no robots (the KTH DynamicMap
// layout, a folder of PCDs): one sensor pose per scan, in recording order, and tracks that
// cannot jump. A robot's sensor moves a little from one of its scans to the next (speed x
// frame interval, a few tens of cm at most) and keeps its mount: the same height above the
// floor and the same tilt (the direction of gravity in the sensor frame) on a ground robot.
// Team-mates' scans interleave in the log, so each scan goes to the track whose predicted
// pose it fits best:
//   cost = (d_xy / s)^2 + (d_z / heightScale)^2 + (tilt / tiltScale)^2
//        + (d_heading / headingScale)^2
// where d_xy / s is the better of two readings of the robot's motion: going on at the
// track's velocity (d_xy against the constant-velocity prediction at that scan's index,
// s = the position scale), or having turned back, stopped or started (d_xy from where the
// track last was, s + the track's speed x the index gap). The position scale grows with the
// index gap, s = min(posScale, posFloor + posPerIndex x gap): the scan right after one of a
// track's own is a small part of a step from it, so a robot that starts a metre from a
// team-mate's first scan starts its own track. A scan that fits no track within `gate`
// starts a new track. Tracks of fewer than `minScans` scans are then merged into the track
// that fits their first scan best (or kept, when none does).
// Robots of one mount driving abreast at one speed can fit one track that steps sideways from
// one to the next at every scan; such a track's scans are far apart at lag 1, even the
// shortest steps (its 10th percentile, where one robot that stops and goes has steps near
// zero), and close at some lag P <= splitMaxLag (every P-th scan is one robot's), and it is
// split by scan position mod P (which assumes the P robots keep their turn in the log while
// abreast).
// Tuned on family seeds 1-99 as benchmark-layout logs, also stressed there: 30 % of the scans
// dropped at random, every 2nd or 3rd scan of each robot kept (longer steps), and every robot
// given one mount (no height or tilt to tell them apart).
// The result is deterministic (scan order only).
#include <Eigen/Geometry>
#include <vector>

namespace ghostlab {

struct ScanTrackParams {
  double posScale = 0.35;      // m: a robot's largest move between its own scans (order of)
  double heightScale = 0.04;   // m
  double tiltScaleDeg = 2.5;   // deg
  double headingScaleDeg = 180.0;  // weak: a robot may turn on the spot between scans
  double posFloor = 0.1;       // m: the position scale at no index gap (pose noise and more)
  double posPerIndex = 0.07;   // m: what it grows by per index of gap, up to posScale
  double gate = 9.0;           // cost above which a scan starts a new track
  int minScans = 3;
  // A track whose scans step more than splitMinStep (m, 10th percentile) from one to the
  // next, and whose median step at some lag 2..splitMaxLag is less than splitRatio of that,
  // is that many robots abreast.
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
