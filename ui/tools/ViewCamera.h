#pragma once
// The selection camera of the 3-D view: core/select's Camera built from the scene's VTK
// camera, for the whole window (the scene is drawn over the whole window, panels on top),
// so a pixel of the mouse is a pixel of the selection.
#include <Eigen/Geometry>

#include "core/select/Camera.h"

namespace ghostlab::ui {

class Scene;

select::Camera selectionCamera(const Scene& scene, int width, int height);

/// Where the ray through `pixel` meets the horizontal plane z = height; false when the
/// ray runs parallel to it or the plane lies behind the camera.
bool pixelOnPlane(const select::Camera& camera, const Eigen::Vector2f& pixel, float height, Eigen::Vector3f& out);

}  // namespace ghostlab::ui
