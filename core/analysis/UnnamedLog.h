#pragma once
// A session as a log that names no robots would give it (the KTH DynamicMap layout, a folder
// of PCDs), without going through files: each frame keeps its sensor pose and its points
// (fused as before) and loses its robot, odometry, covariance and true pose; the robots are
// inferred from pose continuity (core/fusion/ScanTracks.h) and their bodies estimated from
// their sightings (BodyFromSightings.h); the truth keeps ghost / static only (ghost of robot
// 0), as the layout's gt_cloud does. Reading the session's KTH export gives the same frames
// and robots (tests/io/KthRobotInferenceTest).
#include "core/fusion/ScanTracks.h"
#include "core/model/Session.h"

namespace ghostlab {

/// `tracks`, when given, receives the inferred robot of every frame.
Session asUnnamedLog(const Session& session, ScanTracks* tracks = nullptr);

/// The robots of a log that names none, `count` of them (at least one): robot0, robot1, ...,
/// sensor unknown, team colours, bodies to be estimated from sightings ("default"). One alone
/// has no body (Robot::hasBody false: a lone sensor, drawn as its marker and trajectory); a
/// team has bodies, which the position, direction and body filters need.
std::vector<Robot> unnamedRobots(int count);

/// Every frame's robot, in frame order.
std::vector<int> robotOfFrames(const Session& session);

}  // namespace ghostlab
