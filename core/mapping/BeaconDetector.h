#pragma once
// Robot detection by retro-reflective beacons (seed 2, Sec. III-A): laser returns bright as
// only the beacon tape is, at the height a beacon sits, clustered into one sighting per
// beacon. The range and bearing of a sighting are those of the beacon's axis (the target's
// body centre) from the observer's body centre.
#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "core/mapping/Sighting.h"
#include "core/model/Pose2.h"

namespace ghostlab {

class Session;

struct BeaconDetectionParams {
  float minIntensity = 0.9f;     // beacon tape returns ~1, other surfaces well below
  double beaconHeight = 0.70;    // m, expected height of the beacon centre
  double heightTolerance = 0.08; // m either side (validity check: the beacon height fits)
  double beaconRadius = 0.05;    // m; the returns lie on the near side of the cylinder
  double minRange = 0.4;         // m; nearer, diffuse surfaces are as bright (seed 2)
  double clusterGap = 0.15;      // m; returns closer than this in x-y join one beacon
  std::size_t minReturns = 2;    // fewer returns are not trusted as a beacon
  std::size_t maxReturns = 2048; // more bright returns at beacon height in one frame: no beacons (another intensity scale)
};

/// Sightings in one set of returns, given in the observer's body frame (3 floats a point)
/// with one intensity each. The target of each sighting is left at -1. Sightings come in
/// order of bearing.
std::vector<Sighting> detectBeacons(const float* bodyXyz, const float* intensity, std::size_t count,
                                    int observer, double stamp, const BeaconDetectionParams& params = {});

/// Sightings in one frame of a session (its sensor-frame points moved to the body frame by
/// the robot's mount, intensities from the fused cloud). Frame index and stamp filled in.
std::vector<Sighting> detectBeacons(const Session& session, std::size_t frame,
                                    const BeaconDetectionParams& params = {});

/// Names each sighting's target: the team-mate whose position (`positions[r]`, robot r's
/// believed body pose at the sighting's time, one per robot) lies nearest the
/// sighted beacon as placed from `observerPose`, within `gate` metres. Sightings no robot
/// explains keep target -1; two sightings never take the same target.
void associateTargets(std::vector<Sighting>& sightings, const Pose2& observerPose,
                      const std::vector<Pose2>& positions, double gate);

}  // namespace ghostlab
