#pragma once
// A robot of the team: its body, its one sensor and how that sensor is mounted.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <string>

namespace ghostlab {

enum class SensorKind : std::uint8_t {
  DownLaser,    // SICK LMS-200-like, scan plane tilted down ahead of the robot
  UpLaser,      // same, tilted up
  Stereo,       // Bumblebee-2-like RGB-D
  MirrorLaser,  // rotating-mirror 3-D scanner (seed 2)
  Unknown,      // imported data with no sensor description
  Laser2D,      // a 2-D laser (sensor_msgs/LaserScan) whose scan plane is level
  Lidar3D,      // a 3-D lidar (an unorganized PointCloud2 from a robot's log)
  DepthCamera,  // a depth / RGB-D camera (an organized PointCloud2)
};
constexpr int kSensorKindCount = 8;

const char* toString(SensorKind k);
/// Parses the names toString gives; returns false on an unknown name.
bool parseSensorKind(const std::string& name, SensorKind& out);

struct Rgb8 {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb8&) const = default;
};

/// The team's colour for robot `index` (eight, then again): simulated and imported robots alike.
Rgb8 teamColour(int index);

/// Pioneer 3-AT sized body in the robot frame (x forward, z up, origin on the floor
/// under the body centre), a sensor mast, and a retro-reflective beacon cylinder.
struct RobotBody {
  Eigen::Vector3f size{0.5f, 0.5f, 0.3f};  // body box length, width, height (m)
  float wheelClearance = 0.0f;             // box starts this far above the floor (m)
  /// Where the box (and the mast on it) is centred in the robot's pose frame (x forward, y
  /// left, m). Zero for a robot whose pose is its body centre (the simulator, URDFs); a log
  /// that gives only sensor poses (the KTH layout) has robots whose pose is their sensor's,
  /// mounted off the centre, and their estimated bodies say where the box lies from it.
  Eigen::Vector2f centre = Eigen::Vector2f::Zero();
  Eigen::Vector3f mastSize{0.12f, 0.12f, 0.35f};  // mast box on top of the body
  float beaconRadius = 0.05f;
  float beaconHeight = 0.10f;  // the cylinder sits on top of the mast
  // Side colours: front, back, left, right, top.
  std::array<Rgb8, 5> colours{};

  float topOfBody() const { return wheelClearance + size.z(); }
  float topOfMast() const { return topOfBody() + mastSize.z(); }
  float beaconCentreHeight() const { return topOfMast() + 0.5f * beaconHeight; }
  /// Radius of the smallest vertical cylinder about the robot centre containing the body.
  float footprintRadius() const { return 0.5f * std::hypot(size.x(), size.y()); }
  /// Radius about the robot's pose holding the body: its lever arm for a heading error.
  float reachRadius() const { return centre.norm() + footprintRadius(); }
};

struct Robot {
  int id = 0;
  std::string name;
  SensorKind sensor = SensorKind::Unknown;
  RobotBody body;
  /// Where the body came from, for the user: "" for a simulated or saved team (its own), else
  /// "URDF", "config", "estimated from N sightings" or "default" (imported logs).
  std::string bodySource;
  Rgb8 displayColour{200, 200, 200};
  /// False for a sensor that no robot carries as far as the source knows (a lone PCD/PLY,
  /// a folder of scans without robot ids): the view draws a small sensor marker at its
  /// frames' sensor poses, no body box.
  bool hasBody = true;
  /// Sensor frame in the robot body frame.
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();
};

}  // namespace ghostlab
