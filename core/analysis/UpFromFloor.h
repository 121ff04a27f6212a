#pragma once
// Which way is up, as the floor says, for a cloud that does not say it itself (a lone
// unorganized PCD/PLY with an identity VIEWPOINT): the floor plane is fitted once as if z
// were up and once as if the cloud were in a camera's optical frame (y down), and the
// optical convention wins only when its floor is clearly the better one: at least
// kFloorShare of the points, and three times the z floor's inliers. A z-up room (a floor
// and walls) keeps z: its floor then holds about as many points as the y-facing wall.
#include "core/model/FusedCloud.h"
#include "core/model/WorldUp.h"

namespace ghostlab {

inline constexpr double kFloorShare = 0.10;

/// UpConvention::Optical when the floor says so, else UpConvention::ZUp.
UpConvention upFromFloor(const FusedCloud& cloud);

}  // namespace ghostlab
