#pragma once
// The selection camera of the 3-D view: core/select's Camera built from the scene's VTK
// camera for the view rect the scene is drawn in (the window's centre, beside the panels).
// Its pixels are the view's: a mouse position minus viewOrigin() is a pixel of the
// selection, and what lies outside the rect (under a panel, not drawn) is never selected.
#include <Eigen/Geometry>

#include "core/select/Camera.h"

namespace ghostlab::ui {

class Scene;

select::Camera selectionCamera(const Scene& scene, int width, int height);
/// The view rect's top-left corner in the window's pixels (width x height surface).
Eigen::Vector2f viewOrigin(const Scene& scene, int width, int height);

/// Where the ray through `pixel` meets the horizontal plane z = height; false when the
/// ray runs parallel to it or the plane lies behind the camera.
bool pixelOnPlane(const select::Camera& camera, const Eigen::Vector2f& pixel, float height, Eigen::Vector3f& out);

}  // namespace ghostlab::ui
