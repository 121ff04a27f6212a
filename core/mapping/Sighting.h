#pragma once
// A sighting: one robot (the observer) saw a team-mate's beacon at some range and bearing,
// and a mutual detection: two robots saw each other at about the same time and range
// (seed 2, Sec. II and III-A).
#include <cstddef>
#include <vector>

namespace ghostlab {

/// Bearing is measured in the observer's body frame, counter-clockwise from its +x axis
/// (radians); range is the horizontal distance from the observer's body centre to the
/// beacon's axis (metres). The beacon sits above the target's body centre.
struct Sighting {
  int observer = 0;
  int target = -1;          // -1 while the beacon is not yet associated with a robot
  std::size_t frame = 0;    // session frame the beacon returns came from
  double stamp = 0;         // seconds
  double range = 0;         // m
  double bearing = 0;       // rad
  double height = 0;        // beacon centre above the floor (m), as measured
  std::size_t returns = 0;  // number of laser returns in the cluster
};

/// Two sightings in which the two robots saw each other.
struct MutualDetection {
  std::size_t first = 0;   // index of the sighting in which robot a sees robot b
  std::size_t second = 0;  // index of the sighting in which b sees a
};

struct MutualDetectionParams {
  double maxTimeGap = 1.0;    // s between the two sightings
  double maxRangeGap = 0.15;  // m between the two measured separations (validity check)
};

/// Pairs sightings (a sees b) and (b sees a) whose stamps and ranges agree. Each sighting
/// joins at most one pair (the closest in time, then in range). Sightings with no target
/// are ignored. Pairs are listed with first < second, in order of `first`.
std::vector<MutualDetection> findMutualDetections(const std::vector<Sighting>& sightings,
                                                  const MutualDetectionParams& params = {});

}  // namespace ghostlab
