#pragma once
// A robot's body estimated from the log itself, for teams whose logs say nothing of it (no
// URDF, no config): the envelope of the points the other robots' sensors returned around
// this robot's pose, over the whole log. A returned point is a sighting of robot R when it
// lies within `searchRadius` of R's estimated position at its frame's time, above the floor,
// and its world voxel holds no point from a time when no robot was near it (so walls, boxes
// and the floor a robot drives past are not taken for its body). The body is the box about
// R's position holding the sightings up to the 1 - `trim` quantile of their distance from its
// centre line, in R's body frame, standing on the floor; the footprint is square, of the larger
// half-extent seen (team-mates see a robot only from the sides their paths face).
#include <cstddef>
#include <optional>

#include "core/model/Robot.h"
#include "core/model/Session.h"

namespace ghostlab {

struct BodyFromSightingsParams {
  float searchRadius = 0.8f;  // m about the robot's position
  float voxel = 0.10f;        // m, the static-evidence grid
  float floorGap = 0.03f;     // m: returns lower than this are floor
  float maxHeight = 2.0f;     // m
  float trim = 0.02f;         // quantile trimmed off each side of the envelope
  std::size_t minSightings = 50;
  std::size_t minFrames = 5;  // frames of other robots with a sighting
  /// A sighting must also lie nearer to the robot than to any other team-mate (a team
  /// parked close together would otherwise lend each robot its neighbours' bodies).
  bool nearestOnly = false;
};

struct BodySightings {
  RobotBody body;
  std::size_t sightings = 0;  // points
  std::size_t frames = 0;     // other robots' frames that saw it
};

/// The body of `robot` from the session's sightings; nullopt when fewer than minSightings
/// points in minFrames frames saw it.
std::optional<BodySightings> bodyFromSightings(const Session& session, int robot,
                                               const BodyFromSightingsParams& params = {});

/// Every robot whose body is GhostLab's default (Robot::bodySource "default") takes its
/// estimate where there is one: bodySource becomes "estimated from N sightings". Returns how
/// many robots changed.
std::size_t estimateDefaultBodies(Session& session, const BodyFromSightingsParams& params = {});

}  // namespace ghostlab
