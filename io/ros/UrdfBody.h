#pragma once
// What a robot's URDF (/robot_description) says that GhostLab needs: its body, from the
// collision geometry of the links under the base link, and its fixed frame tree (the joints
// at their zero position), from which the sensor mount follows. Parsed with urdfdom
// (Debian's liburdfdom), which stays inside the .cpp.
//
// The body is the axis-aligned box, in the base frame, around every collision shape
// (boxes, cylinders, spheres; a mesh by its file's bounds when the file can be read: STL or
// COLLADA by path, file:// or package://, scaled), made symmetric about the base frame's origin in x and y
// (GhostLab's RobotBody is centred on the robot's position) and standing on the floor:
// heights count from base_footprint when the URDF has one, else from the base link.
#include <optional>
#include <string>
#include <vector>

#include "core/model/Robot.h"
#include "io/ros/RecordedLog.h"

namespace ghostlab::io {

struct UrdfRobot {
  std::string name;                  // the <robot name=...>
  std::string baseLink;              // "base_link", else the root link
  std::optional<RobotBody> body;     // none when no link under the base has collision geometry
  std::size_t shapes = 0;            // collision shapes the body was made of
  std::vector<std::string> skipped;  // shapes that gave no bounds ("mesh package://... not readable")
  std::vector<LogTransform> joints;  // parent link -> child link, every joint at its zero position
};

/// Throws std::runtime_error "<source>: not a valid URDF (...)".
UrdfRobot readUrdf(const std::string& xml, const std::string& source);

}  // namespace ghostlab::io
