#include "core/select/Camera.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace ghostlab::select {

namespace {

Eigen::Matrix4f lookAtMatrix(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                             const Eigen::Vector3f& up) {
  const Eigen::Vector3f f = (target - eye).normalized();
  const Eigen::Vector3f s = f.cross(up).normalized();
  const Eigen::Vector3f u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(eye);
  m(1, 3) = -u.dot(eye);
  m(2, 3) = f.dot(eye);
  return m;
}

void checkPlanes(float n, float f) {
  if (!(n > 0) || !(f > n))
    throw std::invalid_argument("camera: near plane " + std::to_string(n) + " and far plane " +
                                std::to_string(f) + " must satisfy 0 < near < far");
}

}  // namespace

Camera::Camera(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection, Viewport viewport)
    : view_(view), projection_(projection), viewProjection_(projection * view), viewport_(viewport) {
  if (viewport.width <= 0 || viewport.height <= 0)
    throw std::invalid_argument("camera: viewport " + std::to_string(viewport.width) + "x" +
                                std::to_string(viewport.height) + " is empty");
}

Camera Camera::perspective(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                           const Eigen::Vector3f& up, float fovYDegrees, Viewport viewport,
                           float n, float f) {
  checkPlanes(n, f);
  const float aspect = float(viewport.width) / float(std::max(1, viewport.height));
  const float t = std::tan(0.5f * fovYDegrees * std::numbers::pi_v<float> / 180.0f);
  Eigen::Matrix4f p = Eigen::Matrix4f::Zero();
  p(0, 0) = 1.0f / (aspect * t);
  p(1, 1) = 1.0f / t;
  p(2, 2) = -(f + n) / (f - n);
  p(2, 3) = -2.0f * f * n / (f - n);
  p(3, 2) = -1.0f;
  return Camera(lookAtMatrix(eye, target, up), p, viewport);
}

Camera Camera::orthographic(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                            const Eigen::Vector3f& up, float halfHeight, Viewport viewport,
                            float n, float f) {
  checkPlanes(n, f);
  const float aspect = float(viewport.width) / float(std::max(1, viewport.height));
  Eigen::Matrix4f p = Eigen::Matrix4f::Identity();
  p(0, 0) = 1.0f / (aspect * halfHeight);
  p(1, 1) = 1.0f / halfHeight;
  p(2, 2) = -2.0f / (f - n);
  p(2, 3) = -(f + n) / (f - n);
  return Camera(lookAtMatrix(eye, target, up), p, viewport);
}

bool Camera::project(const Eigen::Vector3f& world, ScreenPoint& out) const {
  const Eigen::Vector4f clip = viewProjection_ * world.homogeneous();
  if (!(clip.w() > 0)) return false;
  const float invW = 1.0f / clip.w();
  const float zn = clip.z() * invW;
  if (!(zn >= -1.0f && zn <= 1.0f)) return false;
  out.pixel.x() = (clip.x() * invW + 1.0f) * 0.5f * float(viewport_.width);
  out.pixel.y() = (1.0f - clip.y() * invW) * 0.5f * float(viewport_.height);
  out.depth = -(view_.row(2).dot(world.homogeneous()));
  return true;
}

}  // namespace ghostlab::select
