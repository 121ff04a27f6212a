#pragma once
// Which way is up in a session's world frame. Robot teams, ROS logs and the benchmark
// layout live in a z-up world; depth cameras save their clouds in the optical frame (z
// forward, y down, x right); meshes and scans from graphics tools are often y-up. The
// view's presets, the height colours, the floor plane and its metrics all follow it.
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace ghostlab {

enum class UpConvention : std::uint8_t {
  ZUp,      // "z":       z up; the front view looks along +y; a sensor looks along its +x
  YUp,      // "y":       y up; the front view looks along -z, as a sensor does
  Optical,  // "optical": -y up (y down), z forward, x right: a camera's optical frame
};

/// The world directions of a convention, unit vectors along the axes.
struct UpFrame {
  Eigen::Vector3d up;          // what "above" means: height = p . up
  Eigen::Vector3d forward;     // where the front view looks (perpendicular to up)
  Eigen::Vector3d sensorLook;  // a sensor's viewing axis in its own frame
  Eigen::Vector3d sensorUp;    // its image's up in its own frame
  /// The side view's look direction and the iso view's right: forward x up.
  Eigen::Vector3d right() const { return forward.cross(up); }
  /// The axis index (0 x, 1 y, 2 z) and sign of `up`, for loops over packed xyz.
  int upAxis() const;
  float upSign() const;
};

UpFrame upFrame(UpConvention c);
/// "z", "y", "optical".
const char* toString(UpConvention c);
/// Parses toString's names (and "-y" for optical, "+z"/"+y"); false for anything else.
bool parseUpConvention(const std::string& name, UpConvention& out);
/// "z, y or optical", for messages.
const char* upConventionNames();

}  // namespace ghostlab
