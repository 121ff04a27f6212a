#include "core/sim/Scenario.h"

#include <stdexcept>
#include <string>

namespace ghostlab::sim {

namespace {

SurfaceLook look(Rgb8 c, Rgb8 c2, TextureKind t, float cell, float density, float reflectance) {
  SurfaceLook l;
  l.colour = c;
  l.colour2 = c2;
  l.texture = t;
  l.cell = cell;
  l.density = density;
  l.reflectance = reflectance;
  return l;
}

ObstacleSpec box(std::string name, Eigen::Vector3f lo, Eigen::Vector3f hi, SurfaceLook l,
                 ObstacleSpec::Shape shape = ObstacleSpec::Shape::Box) {
  ObstacleSpec o;
  o.name = std::move(name);
  o.shape = shape;
  o.box = Eigen::AlignedBox3f(lo, hi);
  o.look = l;
  return o;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("scenario: " + what);
}

}  // namespace

RoomSpec defaultRoom() {
  RoomSpec r;
  r.size = {4.0f, 4.0f, 3.5f};
  r.walls = look({214, 204, 182}, {120, 112, 98}, TextureKind::Speckle, 0.04f, 0.35f, 0.45f);
  r.floor = look({128, 110, 92}, {70, 58, 48}, TextureKind::Speckle, 0.03f, 0.5f, 0.3f);
  r.ceiling = look({240, 240, 236}, {200, 200, 196}, TextureKind::Speckle, 0.1f, 0.1f, 0.6f);
  // In the corners, clear of the default oval (centre (2, 2), semi-axes 1.2 x 0.9) and
  // figure-8 with a robot's half-diagonal to spare.
  r.obstacles.push_back(box("table", {0.05f, 3.35f, 0.0f}, {0.95f, 3.95f, 0.75f},
                            look({150, 100, 60}, {90, 58, 34}, TextureKind::Speckle, 0.03f, 0.6f, 0.35f),
                            ObstacleSpec::Shape::Table));
  r.obstacles.push_back(box("box", {3.3f, 0.1f, 0.0f}, {3.9f, 0.7f, 0.5f},
                            look({196, 160, 110}, {120, 90, 60}, TextureKind::Checker, 0.1f, 0.5f, 0.4f)));
  r.obstacles.push_back(box("box", {3.45f, 3.4f, 0.0f}, {3.9f, 3.9f, 0.4f},
                            look({60, 120, 170}, {30, 60, 90}, TextureKind::Speckle, 0.04f, 0.5f, 0.35f)));
  r.obstacles.push_back(box("pillar", {0.3f, 0.3f, 0.0f}, {0.6f, 0.6f, 3.5f},
                            look({170, 170, 165}, {100, 100, 96}, TextureKind::Speckle, 0.03f, 0.4f, 0.4f)));
  return r;
}

RobotSpec teamRobot(int index, SensorKind kind) {
  const Rgb8 c = teamColour(index);
  RobotSpec r;
  r.name = std::string("robot") + std::to_string(index);
  r.displayColour = c;
  // Sides in the robot's colour, the back darker, the top near black (the Pioneer's deck).
  const Rgb8 dark{std::uint8_t(c.r * 3 / 5), std::uint8_t(c.g * 3 / 5), std::uint8_t(c.b * 3 / 5)};
  r.body.colours = {c, dark, c, c, Rgb8{40, 40, 40}};
  r.body.wheelClearance = 0.05f;
  r.body.size = {0.5f, 0.5f, 0.3f};
  r.bodyLook = look({60, 60, 60}, {30, 30, 30}, TextureKind::Speckle, 0.04f, 0.5f, 0.3f);
  r.sensor.kind = kind;
  switch (kind) {
    case SensorKind::DownLaser:
      r.sensor.position = {0.2, 0.0, 0.45};
      r.sensor.pitchDeg = -12.0;
      break;
    case SensorKind::UpLaser:
      r.sensor.position = {0.2, 0.0, 0.45};
      r.sensor.pitchDeg = 20.0;
      break;
    case SensorKind::Stereo:
      r.sensor.position = {0.2, 0.0, 0.5};
      r.sensor.pitchDeg = -8.0;
      break;
    case SensorKind::MirrorLaser:
      // The beacon (on the mast, 0.70 to 0.80 m) sits 0.45 m and more above the scanner, as
      // seed 2 requires for the retro-reflective tape to stand out.
      r.sensor.position = {0.15, 0.0, 0.25};
      r.sensor.pitchDeg = 0.0;
      break;
    case SensorKind::Unknown:
    case SensorKind::Laser2D:
    case SensorKind::Lidar3D:
    case SensorKind::DepthCamera:
      break;
  }
  return r;
}

void validate(const ScenarioSpec& s) {
  require(!s.robots.empty() && s.robots.size() <= 8,
          "robots: a team has 1 to 8 robots, not " + std::to_string(s.robots.size()));
  require(s.room.size.minCoeff() > 0, "room.size: every extent must be positive");
  require(s.track.speed > 0, "track.speed must be positive");
  if (s.track.kind != TrackKind::Waypoints) {
    require(s.track.laps > 0, "track.laps must be positive");
    require(s.track.radii.minCoeff() > 0, "track.radii must be positive");
  }
  if (s.track.stopAndScan) {
    require(s.track.scans >= 1, "track.scans must be at least 1");
    require(s.track.scanSeconds >= 0, "track.scan_seconds must not be negative");
  } else {
    require(s.frameRate > 0, "frame_rate must be positive");
  }
  require(s.measurement.rateHz >= 0, "measurements.rate_hz must not be negative");
  require(s.measurement.sigmaXY > 0 && s.measurement.sigmaThetaDeg > 0,
          "measurements: sigmas must be positive");
  require(s.maxFramesPerRobot >= 0, "max_frames_per_robot must not be negative");
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    const RobotSpec& r = s.robots[i];
    const std::string at = "robots[" + std::to_string(i) + "].";
    require(r.speedScale > 0, at + "speed_scale must be positive");
    if (s.track.kind == TrackKind::Waypoints) {
      require(r.waypoints.size() >= 2, at + "waypoints: a waypoint track needs at least two");
      double len = 0;
      for (std::size_t k = 1; k < r.waypoints.size(); ++k) len += (r.waypoints[k] - r.waypoints[k - 1]).norm();
      require(len > 0, at + "waypoints: the track has no length");
    }
    if (r.phase) require(*r.phase >= 0 && *r.phase <= 1, at + "phase must be in [0, 1]");
    const SensorSpec& ss = r.sensor;
    switch (ss.kind) {
      case SensorKind::DownLaser:
      case SensorKind::UpLaser:
      case SensorKind::Laser2D:
        require(ss.laser.stepDeg > 0 && ss.laser.fovDeg > 0 && ss.laser.fovDeg <= 360,
                at + "sensor: laser step and field must be positive (field at most 360)");
        require(ss.laser.maxRange > 0 && ss.laser.rangeNoise >= 0, at + "sensor: laser range and noise");
        break;
      case SensorKind::Stereo:
        require(ss.stereo.columns > 0 && ss.stereo.rows > 0, at + "sensor: stereo columns and rows must be positive");
        require(ss.stereo.hfovDeg > 0 && ss.stereo.hfovDeg < 180, at + "sensor: stereo field must be in (0, 180)");
        require(ss.stereo.maxRange > 0 && ss.stereo.depthNoise >= 0, at + "sensor: stereo range and noise");
        break;
      case SensorKind::MirrorLaser:
        require(ss.mirror.stepDeg > 0 && ss.mirror.mirrorStepDeg > 0 && ss.mirror.fovDeg > 0,
                at + "sensor: mirror steps and field must be positive");
        require(ss.mirror.mirrorMaxDeg >= ss.mirror.mirrorMinDeg, at + "sensor: mirror angle range is empty");
        require(ss.mirror.maxRange > 0 && ss.mirror.rangeNoise >= 0 && ss.mirror.mirrorOffset >= 0,
                at + "sensor: mirror range, noise and offset");
        break;
      case SensorKind::DepthCamera:
        require(ss.depth.columns > 0 && ss.depth.rows > 0, at + "sensor: depth columns and rows must be positive");
        require(ss.depth.hfovDeg > 0 && ss.depth.hfovDeg < 180, at + "sensor: depth field must be in (0, 180)");
        require(ss.depth.maxRange > 0 && ss.depth.depthNoise >= 0 && ss.depth.depthNoise0 >= 0,
                at + "sensor: depth range and noise");
        require(ss.depth.periodSeconds > 0, at + "sensor: depth pan/nod period must be positive");
        break;
      case SensorKind::Unknown:
      case SensorKind::Lidar3D:
        require(false, at + "sensor.kind: a simulated robot needs a sensor the simulator has (down-laser, up-laser, laser-2d, stereo, mirror-laser, depth-camera)");
    }
  }
}

}  // namespace ghostlab::sim
