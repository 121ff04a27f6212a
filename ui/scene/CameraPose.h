#pragma once
// A camera as plain numbers (no VTK), and the preset views: top, front, side, iso and
// "from robot ID's sensor at time T". Pure geometry, so presets are tested without GL.
#include <Eigen/Geometry>
#include <string>
#include <string_view>

#include "core/model/Session.h"

namespace ghostlab::ui {

struct CameraPose {
  Eigen::Vector3d position{0, 0, 10};
  Eigen::Vector3d focalPoint{0, 0, 0};
  Eigen::Vector3d viewUp{0, 1, 0};
  double viewAngleDeg = 30;  // vertical field of view (perspective)
};

enum class ViewPreset { Top, Front, Side, Iso, Robot };

/// A parsed --view: a preset, or the sensor view of `robot` at session time `time`.
struct ViewSpec {
  ViewPreset preset = ViewPreset::Iso;
  int robot = -1;
  double time = 0;
};

/// Parses "top", "front", "side", "iso" or "robot:ID@TIME" (TIME in seconds). Throws
/// std::invalid_argument naming the bad value and the accepted forms.
ViewSpec parseViewSpec(std::string_view text);
std::string toString(const ViewSpec& v);

/// The region presets frame: the room when the session knows it, else the cloud's bounds
/// (a unit box at the origin for an empty session).
Eigen::AlignedBox3d sceneBounds(const Session& s);

/// Camera that shows all of `box` from the preset's direction (Top looks down -z with +y
/// up; Front looks along +y; Side looks along -x; Iso from the -x -y +z octant), with the
/// box's bounding sphere filling the view angle at `aspect` = width / height.
CameraPose framePreset(ViewPreset preset, const Eigen::AlignedBox3d& box, double aspect,
                       double viewAngleDeg = 30);
/// Camera at robot `robot`'s sensor at time `time` (estimated pose; the true pose when the
/// session has no estimate), looking along the sensor's +x axis with a 60 degree view.
/// Throws std::invalid_argument for an unknown robot or a robot with no frames.
CameraPose robotSensorView(const Session& s, int robot, double time);
/// Resolves any ViewSpec against the session.
CameraPose cameraFor(const Session& s, const ViewSpec& view, double aspect);
/// Keeps the view direction and frames `box` (focus on a selection).
CameraPose focusOn(const CameraPose& from, const Eigen::AlignedBox3d& box, double aspect);

}  // namespace ghostlab::ui
