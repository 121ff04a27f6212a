#pragma once
// Selection through the screen: the points whose projection lands in a rasterised shape,
// either all of them ("through the cloud") or only those not hidden behind a nearer point
// ("visible points only", with a software depth buffer over the shape's bounding box).
#include "core/select/Camera.h"
#include "core/select/DepthBuffer.h"
#include "core/select/PointSet.h"
#include "core/select/ScreenMask.h"
#include "core/select/Selection.h"

namespace ghostlab::select {

enum class DepthTest : std::uint8_t { Through, VisibleOnly };

/// Shown points projecting (within near..far) into a pixel of `shape`. TBB-parallel.
Selection selectOnScreen(const PointSet& points, const Camera& camera, const ScreenMask& shape,
                         DepthTest test, const VisibilityOptions& options = {});

/// Same with a depth buffer built beforehand (null = through the cloud); the buffer must
/// come from the same camera and cover the shape to give visible-only results.
Selection selectOnScreen(const PointSet& points, const Camera& camera, const ScreenMask& shape,
                         const DepthBuffer* depth);

}  // namespace ghostlab::select
