#pragma once
// A camera as plain numbers (no VTK), and the preset views: top, front, side, iso and
// "from robot ID's sensor at time T". Pure geometry, so presets are tested without GL.
#include <Eigen/Geometry>
#include <string>
#include <string_view>

#include "core/model/Session.h"
#include "core/model/WorldUp.h"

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
/// The same for a session with no room, from its cloud's bounds over `points` points: a
/// unit box when there are none, a flat or point-like box given 1 mm of depth.
Eigen::AlignedBox3d sceneBoundsOfCloud(const Eigen::AlignedBox3f& cloud, std::size_t points);

/// Camera that shows all of `box` from the preset's direction relative to the world's up
/// (core/model/WorldUp: up, forward, right = forward x up). Top looks down -up with
/// forward at the top of the image; Front looks along forward; Side looks along -right;
/// Iso from the -right -forward +up octant. In a z-up world: Top looks down -z with +y up,
/// Front along +y, Side along -x, Iso from the -x -y +z octant. The box's corners fill the
/// view angle at `aspect` = width / height.
CameraPose framePreset(ViewPreset preset, const Eigen::AlignedBox3d& box, double aspect,
                       double viewAngleDeg = 30, UpConvention up = UpConvention::ZUp);
/// Camera at robot `robot`'s sensor at time `time` with a 60 degree view. A robot with a
/// body: its estimated pose (the true pose when the session has no estimate) and mount,
/// looking along the sensor's +x with +z up. A sensor no robot carries (Robot::hasBody
/// false): the sensor pose of its frame at or before `time` (its first frame before it),
/// looking along the session convention's sensor axis (+z for the optical frame) with
/// its image's up. Throws std::invalid_argument for an unknown robot or one with no frames.
CameraPose robotSensorView(const Session& s, int robot, double time);
/// The view a session opens in: a cloud seen by a lone sensor in a camera's frame (up not
/// z, no robot body) from its own sensor's side (Front: along the viewing axis, right way
/// up, the cloud filling the view, as pcl_viewer and CloudCompare open it), else Iso.
ViewSpec firstLookView(const Session& s);
/// Resolves any ViewSpec against the session.
CameraPose cameraFor(const Session& s, const ViewSpec& view, double aspect);
/// The same with the session's sceneBounds given (a shown session keeps them: SceneBounds).
CameraPose cameraFor(const Session& s, const ViewSpec& view, double aspect, const Eigen::AlignedBox3d& bounds);
/// Keeps the view direction and frames `box` (focus on a selection).
CameraPose focusOn(const CameraPose& from, const Eigen::AlignedBox3d& box, double aspect);

}  // namespace ghostlab::ui
