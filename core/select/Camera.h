#pragma once
// The camera a selection is made through: a view matrix (world -> eye, OpenGL convention,
// looking down -z), a projection matrix (eye -> clip, NDC in [-1, 1]^3) and a viewport in
// pixels. Pixel coordinates are the mouse's: origin at the top-left corner of the view, x to
// the right, y down; pixel (i, j) covers [i, i+1) x [j, j+1) and its centre is (i+0.5, j+0.5).
// VTK gives the two matrices as vtkCamera::GetModelViewTransformMatrix() and
// GetProjectionTransformMatrix(aspect, -1, 1) (row-major, copy element by element).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ghostlab::select {

struct Viewport {
  int width = 0;
  int height = 0;
};

/// Where a world point lands on screen.
struct ScreenPoint {
  Eigen::Vector2f pixel;  // continuous pixel coordinates (see the file comment)
  float depth = 0;        // distance in front of the camera along its view axis (m)
};

class Camera {
 public:
  Camera() = default;
  /// Throws std::invalid_argument for an empty viewport.
  Camera(const Eigen::Matrix4f& view, const Eigen::Matrix4f& projection, Viewport viewport);

  /// Perspective camera at `eye` looking at `target`; fovY in degrees.
  static Camera perspective(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                            const Eigen::Vector3f& up, float fovYDegrees, Viewport viewport,
                            float nearPlane = 0.05f, float farPlane = 100.0f);
  /// Orthographic camera showing 2 * halfHeight metres vertically.
  static Camera orthographic(const Eigen::Vector3f& eye, const Eigen::Vector3f& target,
                             const Eigen::Vector3f& up, float halfHeight, Viewport viewport,
                             float nearPlane = 0.05f, float farPlane = 100.0f);

  const Eigen::Matrix4f& view() const { return view_; }
  const Eigen::Matrix4f& projection() const { return projection_; }
  const Eigen::Matrix4f& viewProjection() const { return viewProjection_; }
  Viewport viewport() const { return viewport_; }

  /// Projects a world point. False when it lies outside the near..far depth range (behind
  /// the camera included); a point beside the viewport still projects (pixel outside it).
  bool project(const Eigen::Vector3f& world, ScreenPoint& out) const;

 private:
  Eigen::Matrix4f view_ = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f projection_ = Eigen::Matrix4f::Identity();
  Eigen::Matrix4f viewProjection_ = Eigen::Matrix4f::Identity();
  Viewport viewport_;
};

}  // namespace ghostlab::select
