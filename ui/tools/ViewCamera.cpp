#include "ui/tools/ViewCamera.h"

#include <cmath>

#include "ui/scene/Scene.h"

namespace ghostlab::ui {

select::Camera selectionCamera(const Scene& scene, int width, int height) {
  const ViewRect r = scene.viewportIn(width, height);
  return select::Camera(scene.worldToEye(width, height).cast<float>(), scene.eyeToClip(width, height).cast<float>(),
                        select::Viewport{r.width, r.height});
}

Eigen::Vector2f viewOrigin(const Scene& scene, int width, int height) {
  const ViewRect r = scene.viewportIn(width, height);
  return {float(r.x), float(r.y)};
}

bool pixelOnPlane(const select::Camera& camera, const Eigen::Vector2f& pixel, float height, Eigen::Vector3f& out) {
  const auto vp = camera.viewport();
  const float ndcX = 2.0f * pixel.x() / float(vp.width) - 1.0f;
  const float ndcY = 1.0f - 2.0f * pixel.y() / float(vp.height);
  const Eigen::Matrix4f inverse = camera.viewProjection().inverse();
  auto unproject = [&](float ndcZ) {
    const Eigen::Vector4f h = inverse * Eigen::Vector4f(ndcX, ndcY, ndcZ, 1.0f);
    return Eigen::Vector3f(h.head<3>() / h.w());
  };
  const Eigen::Vector3f nearPoint = unproject(-1.0f), farPoint = unproject(1.0f);
  const Eigen::Vector3f dir = farPoint - nearPoint;
  if (std::abs(dir.z()) < 1e-9f) return false;
  const float t = (height - nearPoint.z()) / dir.z();
  if (t < 0) return false;
  out = nearPoint + t * dir;
  return true;
}

}  // namespace ghostlab::ui
