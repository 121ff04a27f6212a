#pragma once
// The scenario family: a whole team drawn from a seed (`family:SEED`), so filters can be
// developed on some seeds and judged on others they were never tuned on.
//
// A seed draws, each from its own part of one random stream:
// - the room: a rectangle (4-8 m a side), an L (a rectangle with one corner walled off) or
//   two rooms joined by a corridor (1.2-1.8 m wide); ceiling 2.6-3.6 m; surfaces of random
//   colour and texture; 2-6 pieces of clutter (boxes, tables, pillars) along the walls;
// - the team's sensor kind: depth cameras, tilted 2-D lasers, stereo, mirror scanners, or
//   mixed (each robot its own), and 2-5 robots;
// - per robot: a box or cylinder body (0.3-0.65 m across, 0.2-0.45 m high, 2-8 cm clear of
//   the floor), with or without a mast and beacon; the sensor on top at the front:
//   laser-2d pitched -30..+30 deg (fields 180-270 deg, 0.5 or 1 deg steps), depth camera of
//   55-90 deg field that pans or nods (or neither), stereo, or the mirror scanner; a speed
//   (0.6-1.4 x the team's 0.2-0.45 m/s);
// - routes: waypoint polylines through the free floor, drawn until no two robots ever
//   overlap and every robot comes within 1.8 m of a team-mate (the frames stop before the
//   first near-collision when no draw is clean);
// - pose noise: odometry drift and pose fixes (0.5-2 Hz, 2-6 cm, 1-3 deg).
// The same seed gives the same spec on every machine (std::mt19937_64 and our own uniform
// mapping; no std:: distributions, whose output the standard leaves to the library).
#include <cstdint>
#include <string>
#include <vector>

#include "core/sim/Scenario.h"

namespace ghostlab::sim {

/// The kinds of team the family draws, as the eval table groups them.
enum class FamilyTeam : std::uint8_t { Depth, Laser, Stereo, Mirror, Mixed };
constexpr int kFamilyTeamCount = 5;
const char* toString(FamilyTeam t);

struct FamilyDraw {
  ScenarioSpec spec;
  FamilyTeam team = FamilyTeam::Mixed;
  std::vector<std::string> summary;  // what the seed drew, one line each (room, robots)
};

FamilyDraw drawFamily(std::uint64_t seed);

/// Text for `simulate --list`: what the family draws and how to name a member.
std::string familyDescription();

}  // namespace ghostlab::sim
