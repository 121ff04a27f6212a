#pragma once
// What the robot-team simulator is asked to simulate: the room, the robots and their sensors,
// the track they drive, and how noisy their odometry and pose fixes are. Plain data with
// defaults that give a sensible team; io/ScenarioReader.h reads it from JSON.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/model/Robot.h"

namespace ghostlab::sim {

/// How a surface looks to a camera (colour, texture) and to a laser (reflectance).
enum class TextureKind : std::uint8_t {
  Plain,    // one colour; a stereo camera finds no texture, so no points
  Checker,  // squares of `colour` and `colour2`, textured everywhere
  Speckle,  // `colour` with spots of `colour2` on a `density` share of the cells;
            // stereo matches only on the spots
};

struct SurfaceLook {
  Rgb8 colour{180, 180, 180};
  Rgb8 colour2{90, 90, 90};
  TextureKind texture = TextureKind::Speckle;
  float cell = 0.05f;     // texture cell size (m)
  float density = 0.5f;   // Speckle: share of textured cells
  float reflectance = 0.3f;  // laser intensity in [0, 1] (beacons are 1)
};

/// A static obstacle. A Table expands into a top slab and four legs inside `box`.
struct ObstacleSpec {
  enum class Shape : std::uint8_t { Box, Table };
  std::string name;  // "table", "box", "pillar", ...
  Shape shape = Shape::Box;
  Eigen::AlignedBox3f box{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero()};
  SurfaceLook look;
  float tableTop = 0.04f;  // Table: top thickness (m)
  float tableLeg = 0.05f;  // Table: leg side (m)
};

struct RoomSpec {
  Eigen::Vector3f size{4.0f, 4.0f, 3.5f};  // x, y extent from the origin corner; ceiling
  SurfaceLook walls, floor, ceiling;
  std::vector<ObstacleSpec> obstacles;
};

/// The default 4 x 4 m room, 3.5 m ceiling: textured walls and floor, a plain ceiling with
/// a checker panel band, a table, two boxes and a pillar in the corners, clear of the
/// default tracks.
RoomSpec defaultRoom();

/// SICK LMS-200-like 2-D laser: a fan of beams in the sensor's x-y plane.
struct LaserSpec {
  double fovDeg = 180.0;
  double stepDeg = 1.0;    // 0.5 or 1
  double maxRange = 8.0;   // m
  double rangeNoise = 0.01;  // m, standard deviation (clamped at 3 sigma)
};

/// Bumblebee-2-like stereo RGB-D camera: a pinhole grid of rays (subsampled pixels).
/// Points only where the surface is textured; depth noise sigma = depthNoise * z^2.
struct StereoSpec {
  double hfovDeg = 66.0;
  int columns = 160;  // rays across (one per block of pixels)
  int rows = 120;     // rays down; vertical field follows from the aspect
  double maxRange = 6.0;
  double depthNoise = 0.0017;  // m per m^2 (f = 493 px, baseline 0.12 m, 0.1 px disparity)
};

/// Rotating-mirror 3-D scanner of seed 2: an LMS-200 fan (bearing t) whose plane a mirror
/// at distance d in front of the scanner tilts to angle f about the sensor's y axis.
/// A return at range r maps to x = (r cos t - d) cos f + d, y = r sin t,
/// z = (r cos t - d) sin f (DESIGN.md item 9).
struct MirrorSpec {
  double fovDeg = 180.0;    // bearing field
  double stepDeg = 1.0;     // bearing step
  double mirrorMinDeg = -10.0;  // mirror plane angle range (100 deg field, seed 2)
  double mirrorMaxDeg = 90.0;
  double mirrorStepDeg = 2.0;
  double mirrorOffset = 0.1;  // d (m)
  double maxRange = 8.0;
  double rangeNoise = 0.01;
};

/// Depth camera (time-of-flight / structured light): a pinhole grid of rays along the
/// sensor's +x (y left, z up in the image, as StereoSpec) that returns a point on every
/// surface, textured or not, with depth noise sigma = depthNoise0 + depthNoise * z^2. The
/// camera may sit on a pan or tilt unit that swings it sinusoidally about the mount's z axis
/// (pan) or y axis (nod); its points are reported in the unit's base frame (the mount), so
/// the frame's sensor pose stays body pose * mount.
struct DepthSpec {
  enum class Motion : std::uint8_t { Fixed, Pan, Nod };
  double hfovDeg = 70.0;
  int columns = 64;
  int rows = 48;
  double maxRange = 5.0;
  double depthNoise0 = 0.003;   // m
  double depthNoise = 0.002;    // m per m^2
  Motion motion = Motion::Fixed;
  double amplitudeDeg = 0.0;    // swing either side of the mount's direction
  double periodSeconds = 4.0;   // one full swing
  double phase = 0.0;           // fraction of a period at t = 0
};

struct SensorSpec {
  SensorKind kind = SensorKind::DownLaser;
  Eigen::Vector3d position{0.2, 0.0, 0.4};  // sensor origin in the body frame (m)
  double pitchDeg = -12.0;  // positive tilts the sensor's x axis up
  double yawDeg = 0.0;      // positive turns the sensor's x axis to the robot's left
  LaserSpec laser;
  StereoSpec stereo;
  MirrorSpec mirror;
  DepthSpec depth;  // kind DepthCamera
};

struct RobotSpec {
  std::string name;
  SensorSpec sensor;
  RobotBody body;             // size and side colours (front, back, left, right, top)
  SurfaceLook bodyLook;       // texture and reflectance of the body sides
  /// The body's shape for the ray caster: the box of `body.size`, or the vertical cylinder
  /// inscribed in it (diameter min(size.x, size.y)); the session's Robot keeps the box,
  /// which contains the cylinder.
  bool cylinderBody = false;
  /// This robot drives at speedScale * track.speed.
  double speedScale = 1.0;
  /// Waypoint tracks driven while scanning: the arc length along the waypoints at each
  /// frame instant, in place of constant speed (a robot that waits for a team-mate to
  /// pass); the last value holds after its end. Empty: constant speed.
  std::vector<double> schedule;
  Rgb8 displayColour{200, 200, 200};
  /// Start along the track as a fraction of its length; default spreads the team evenly
  /// (oval: i / n, so two robots are half an oval apart; figure-8: i / (2n)).
  std::optional<double> phase;
  /// Waypoint track: this robot's waypoints (x, y) in the room.
  std::vector<Eigen::Vector2d> waypoints;
};

/// Robot `index` of a team with the standard palette (red, blue, green, yellow, ...), a
/// Pioneer 3-AT body, and the sensor `kind` mounted as GhostLab's scenarios mount it:
/// lasers at the front, 0.45 m up, down-laser pitched -12 deg, up-laser +20 deg; stereo
/// 0.5 m up, pitched -8 deg; the mirror scanner 0.3 m up, level.
RobotSpec teamRobot(int index, SensorKind kind);

enum class TrackKind : std::uint8_t {
  Oval,       // ellipse about `centre` with semi-axes `radii`, counter-clockwise
  Figure8,    // lemniscate of Gerono about `centre`, half-extents `radii`
  Waypoints,  // each robot's own polyline (RobotSpec::waypoints)
};

struct TrackSpec {
  TrackKind kind = TrackKind::Oval;
  Eigen::Vector2d centre{2.0, 2.0};
  Eigen::Vector2d radii{1.2, 0.9};
  double laps = 2.0;    // closed tracks; a waypoint track is driven once
  double speed = 0.3;   // m/s
  /// Stop-and-scan: robots stop `scans` times (all at once), one frame per stop, evenly
  /// spaced along the driven length (waypoint tracks: at the waypoints); otherwise frames
  /// are taken at `frameRate` while driving.
  bool stopAndScan = false;
  int scans = 20;
  double scanSeconds = 20.0;  // stop-and-scan: time one full scan takes (seed 2: 20 s)
};

/// Odometry error, drifting as real odometry does: each robot draws a fixed scale error
/// and heading drift once (systematic), plus random noise on every increment.
struct OdometrySpec {
  double scaleSigma = 0.02;        // std of the per-robot distance scale error
  double driftDegPerMetreSigma = 1.0;  // std of the per-robot heading drift (deg per m)
  double transNoise = 0.01;        // random translation noise, m per sqrt(m)
  double rotNoiseDeg = 0.5;        // random heading noise, deg per sqrt(m)
};

/// Absolute pose fixes (an overhead tracker, a localizer) that the session's Kalman
/// filter fuses; 0 Hz means none.
struct MeasurementSpec {
  double rateHz = 1.0;
  double sigmaXY = 0.05;     // m
  double sigmaThetaDeg = 2.0;
};

struct ScenarioSpec {
  std::string name = "custom";
  RoomSpec room = defaultRoom();
  std::vector<RobotSpec> robots;  // 1 to 8
  TrackSpec track;
  double frameRate = 5.0;  // frames per second per robot while driving
  OdometrySpec odometry;
  MeasurementSpec measurement;
  /// Optional cap on the frames per robot (0 = no cap), to make cheap test runs of big
  /// scenarios.
  int maxFramesPerRobot = 0;
  /// What the scenario is, for the user (a family member's draw); the session keeps them
  /// as its notes.
  std::vector<std::string> notes;
};

/// Throws std::invalid_argument naming the field when the spec cannot be simulated
/// (no robots or more than 8, a non-positive speed or rate, a waypoint track with fewer
/// than two waypoints for a robot, ...).
void validate(const ScenarioSpec& spec);

}  // namespace ghostlab::sim
