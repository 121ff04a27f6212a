#pragma once
// The spotlight (SPF) boxes as the 3-D view shows and grabs them: translucent boxes (the
// selected one brighter, with its face, corner and centre handles as small solid cubes), the
// construction step being traced, and the screen geometry of the box widget - the pick ray
// under a pixel and the handle nearest a pixel - from the scene's world -> clip matrix.
// Pure maths and SceneBox lists: Scene::setBoxes draws them.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "core/analysis/SpotlightSet.h"
#include "core/filters/SpotlightBuilder.h"
#include "ui/scene/Scene.h"

namespace ghostlab::ui {

namespace spotlightColours {
inline constexpr Rgb8 kBox{255, 210, 0};
inline constexpr Rgb8 kSelected{255, 140, 0};
inline constexpr Rgb8 kHandle{255, 255, 255};
inline constexpr Rgb8 kStepBox{0, 220, 255};
inline constexpr Rgb8 kStepPoint{255, 230, 40};
inline constexpr Rgb8 kStepDistant{255, 40, 200};
}  // namespace spotlightColours

/// The handles the view offers on a box: its 6 faces, its centre, then its 8 corners (a
/// corner moves the three faces meeting there, core BoxDrag).
std::vector<BoxHandle> widgetHandles();

/// Boxes for the scene: every spotlight translucent, the selected one (or none: -1) with
/// its handles as cubes of `handleSize` metres.
std::vector<SceneBox> spotlightSceneBoxes(const SpotlightSet& set, int selected, float handleSize);
/// The boxes of a traced construction step: its slice box (when it has one).
std::vector<SceneBox> stepSceneBoxes(const SpotlightSlice& step);

/// The pick ray under window pixel (x, y) (top-left origin) of a width x height view.
Ray pickRay(const Eigen::Matrix4d& worldToClip, int width, int height, double x, double y);
/// Window pixel of a world point; nothing when it lies behind the camera.
std::optional<Eigen::Vector2d> toPixel(const Eigen::Matrix4d& worldToClip, int width, int height,
                                       const Eigen::Vector3f& world);

struct HandlePick {
  std::size_t box = 0;
  BoxHandle handle;
  double pixels = 0;  // distance from the pointer to the handle on screen
};
/// The handle (of any box) nearest pixel (x, y) within `radius` pixels; the selected box's
/// handles win ties.
std::optional<HandlePick> pickHandle(const SpotlightSet& set, int selected, const Eigen::Matrix4d& worldToClip,
                                     int width, int height, double x, double y, double radius);

}  // namespace ghostlab::ui
