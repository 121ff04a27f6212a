#pragma once
// Named team scenarios (assets/scenarios/NAME.json) and scenario files.
//
// A scenario file is one JSON object; every key but "robots" is optional and defaults to
// ScenarioSpec's defaults (the default room, an oval lap). Unknown keys are errors.
//   name, frame_rate, max_frames_per_robot,
//   room: {size [x,y,z], walls|floor|ceiling: LOOK,
//          obstacles: [{name, shape "box"|"table", min [x,y,z], max [x,y,z], look: LOOK,
//                       table_top, table_leg}]}   (obstacles, when given, replace the default)
//   LOOK: {colour [r,g,b], colour2 [r,g,b], texture "plain"|"checker"|"speckle", cell,
//          density, reflectance}
//   robots: [{name, display_colour, phase, waypoints [[x,y],...], body_look: LOOK,
//             body: {size, wheel_clearance, mast_size, beacon_radius, beacon_height,
//                    colours: {front, back, left, right, top}},
//             sensor: {kind "down-laser"|"up-laser"|"stereo"|"mirror-laser", position,
//                      pitch_deg, yaw_deg, range_m,
//                      lasers: fov_deg, step_deg, noise_m;
//                      stereo: fov_deg, columns, rows, depth_noise;
//                      mirror: fov_deg, step_deg, mirror_min_deg, mirror_max_deg,
//                              mirror_step_deg, mirror_offset_m, noise_m}}]
//   track: {kind "oval"|"figure8"|"waypoints", centre, radii, laps, speed, stop_and_scan,
//           scans, scan_seconds}
//   odometry: {scale_sigma, drift_deg_per_m_sigma, trans_noise, rot_noise_deg}
//   measurements: {rate_hz, sigma_xy, sigma_theta_deg}
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/Scenario.h"

namespace ghostlab::io {

/// "family:SEED" draws the family member SEED (core/sim/ScenarioFamily.h).
/// A name (no '/' and no ".json") resolves to assets/scenarios/NAME.json; anything else is
/// read as a path. Throws std::runtime_error: for an unknown name, listing the known ones;
/// for a malformed file, naming the file and the key.
sim::ScenarioSpec loadScenario(const std::string& nameOrPath);

/// Reads a scenario from JSON text; `source` names it in error messages.
sim::ScenarioSpec parseScenario(const std::string& json, const std::string& source);

/// A simulated session named by a `sim:` path: "sim:NAME[:SEED]" (seed 1 when not given)
/// or "sim:family:SEED[:NOISE_SEED]" (the family member SEED, its noise seed SEED unless
/// given). Throws std::runtime_error naming the path for a bad seed or an unknown name.
struct SimulationRequest {
  sim::ScenarioSpec spec;
  std::uint64_t seed = 1;
};
SimulationRequest parseSimPath(const std::string& arg);

/// "family:SEED": true and the seed; false for any other name.
bool parseFamilyName(const std::string& name, std::uint64_t& seed);

/// Names of the scenarios in assets/scenarios/, sorted.
std::vector<std::string> scenarioNames();

}  // namespace ghostlab::io
