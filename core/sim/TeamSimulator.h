#pragma once
// The robot-team simulator: drives the team of a ScenarioSpec around its track and makes a
// Session of it. Frames are taken by every robot at the same instants; each frame carries
// the true pose, drifting odometry, a pose fix when one is due, and points in the sensor
// frame cast from the TRUE pose (so the fused cloud, registered with the filtered estimate,
// shows real registration error). Every point is labelled: static, or ghost of the robot
// its ray hit. Deterministic for a seed: each frame's noise comes from (seed, frame index),
// whatever the threads.
#include <cstdint>

#include "core/Progress.h"
#include "core/model/Session.h"
#include "core/sim/Scenario.h"

namespace ghostlab::sim {

/// Throws std::invalid_argument (see validate()) for a spec that cannot be simulated.
Session simulate(const ScenarioSpec& spec, std::uint64_t seed, Progress* progress = nullptr);

/// The robot of the team as the session describes it (body, colours, sensor mount).
Robot makeRobot(const RobotSpec& spec, int id);

}  // namespace ghostlab::sim
