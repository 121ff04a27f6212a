#pragma once
// Analytic ray casting against the simulated scene: the room's walls, floor and ceiling
// (from inside), its obstacle boxes, and each robot's body box, mast box and beacon
// cylinder at the robot's pose of the moment. Every hit says what it struck.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/model/Pose2.h"
#include "core/model/Robot.h"
#include "core/sim/RoomGeometry.h"
#include "core/sim/Scenario.h"

namespace ghostlab::sim {

enum class HitKind : std::uint8_t { None, Wall, Floor, Ceiling, Obstacle, Body, Mast, Beacon };

struct RayHit {
  double distance = 0;  // along the unit ray direction (m)
  HitKind kind = HitKind::None;
  int index = -1;       // wall 0..3, obstacle box index, or robot id for Body/Mast/Beacon
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // world, facing the ray
  float u = 0, v = 0;   // surface coordinates (m) for the texture
  std::uint32_t surfaceId = 0;
  const SurfaceLook* look = nullptr;

  bool hit() const { return kind != HitKind::None; }
  bool onRobot() const { return kind == HitKind::Body || kind == HitKind::Mast || kind == HitKind::Beacon; }
};

/// A robot's pose at the moment of a frame, with its rotation precomputed.
struct RobotPlacement {
  double x = 0, y = 0, c = 1, s = 0;
  static RobotPlacement of(const Pose2& p);
};

/// The look of a retro-reflective beacon (reflectance 1).
SurfaceLook beaconLook();

class RayScene {
 public:
  RayScene(const RoomSpec& room, const std::vector<RobotSpec>& robots);

  /// First surface along origin + t * dir (dir of unit length), 0 < t <= maxRange.
  /// `placements` holds one entry per robot; robot `self` (the sensor's own) is skipped.
  RayHit cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double maxRange,
              const RobotPlacement* placements, int self) const;

  std::size_t robotCount() const { return robots_.size(); }

 private:
  struct RobotShape {
    Eigen::AlignedBox3d body, mast;
    bool cylinder = false;      // the body is the vertical cylinder inscribed in `body`
    double bodyRadius = 0;      // cylinder radius
    double beaconRadius, beaconZ0, beaconZ1;
    double reach;  // horizontal radius containing every part
    std::array<SurfaceLook, 6> faceLooks;  // -x, +x, -y, +y, -z, +z of the body
    SurfaceLook mastLook;
  };
  Eigen::Vector3d size_;
  SurfaceLook walls_, floor_, ceiling_;
  std::vector<StaticBox> boxes_;
  std::vector<RobotShape> robots_;
  SurfaceLook beacon_;
};

}  // namespace ghostlab::sim
