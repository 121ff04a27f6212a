#pragma once
// The per-point projection kernel shared by the screen-space selectors: a camera's
// view-projection rows unpacked into scalars so the loop is a handful of multiply-adds and
// comparisons, with no branch other than the final test. Internal to core/select.
#include "core/select/Camera.h"

namespace ghostlab::select {

struct Projector {
  float m[4][4];   // view-projection, row-major
  float d[4];      // view row 2 (negated): eye depth = d . (x, y, z, 1)
  float halfW, halfH;

  explicit Projector(const Camera& c) {
    const Eigen::Matrix4f& vp = c.viewProjection();
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) m[r][k] = vp(r, k);
    for (int k = 0; k < 4; ++k) d[k] = -c.view()(2, k);
    halfW = 0.5f * float(c.viewport().width);
    halfH = 0.5f * float(c.viewport().height);
  }

  /// Pixel coordinates of p; returns whether p lies within the near..far range. Pixel
  /// values are meaningless (possibly NaN) when it returns false.
  inline bool project(const float* p, float& px, float& py) const {
    const float x = p[0], y = p[1], z = p[2];
    const float cx = m[0][0] * x + m[0][1] * y + m[0][2] * z + m[0][3];
    const float cy = m[1][0] * x + m[1][1] * y + m[1][2] * z + m[1][3];
    const float cz = m[2][0] * x + m[2][1] * y + m[2][2] * z + m[2][3];
    const float cw = m[3][0] * x + m[3][1] * y + m[3][2] * z + m[3][3];
    const float iw = 1.0f / cw;
    px = (cx * iw + 1.0f) * halfW;
    py = (1.0f - cy * iw) * halfH;
    const float zn = cz * iw;
    return (cw > 0.0f) & (zn >= -1.0f) & (zn <= 1.0f);
  }

  inline float depth(const float* p) const { return d[0] * p[0] + d[1] * p[1] + d[2] * p[2] + d[3]; }
};

}  // namespace ghostlab::select
