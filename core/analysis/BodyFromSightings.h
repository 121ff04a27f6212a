#pragma once
// A robot's body estimated from the log itself, for teams whose logs say nothing of it (no
// URDF, no config): the envelope of the points the other robots' sensors returned around
// this robot's pose, over the whole log. A returned point is a sighting of robot R when it
// lies within `searchRadius` of R's estimated position at its frame's time, above the floor,
// and its world voxel holds no point from a time when no robot was near it (so walls, boxes
// and the floor a robot drives past are not taken for its body). The sightings are then taken
// in R's pose frame, where the body stands still while what else lies near R moves: only the
// columns (`cell` m square, any height: a tilted scan plane crosses the body at another height
// each time) of that frame that at least `minFrameShare` of the frames seeing R returned a
// point in are kept. The body is the box holding the kept sightings from the `trim` to the
// 1 - `trim` quantile forward and back, to the 1 - `trim` quantile of their distance from R's
// centre line left and right, standing on the floor. R's pose is its sensor's where the log
// gives nothing else (the KTH layout), and the sensor sits off the body centre, so the box has
// a `centre` offset from the pose. (Measured on family seeds 1-99 as benchmark-layout logs:
// the envelope of every sighting, centred on the pose, gave boxes 2-3 times the true size;
// voxels in place of columns took the tilted lasers' worst seed from 98.4 to 96.6 AA; a share
// of 1, 2 or 3 % moved each kind's mean AA by at most 0.2.)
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
  float cell = 0.05f;         // m, the columns of R's frame that count the frames seeing them
  float minFrameShare = 0.02f;  // of the frames that saw R, at least this share per body column (at least 2)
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
