#pragma once
// Selection by a 3-D box in the world (the box widget's): an oriented box given by its
// pose (box frame -> world, box centred on the frame's origin) and half extents.
#include <Eigen/Geometry>

#include "core/select/PointSet.h"
#include "core/select/Selection.h"

namespace ghostlab::select {

struct SelectionBox {
  Eigen::Isometry3f pose = Eigen::Isometry3f::Identity();
  Eigen::Vector3f halfSize = Eigen::Vector3f::Zero();

  static SelectionBox fromAligned(const Eigen::AlignedBox3f& box);
  /// Inside or on a face.
  bool contains(const Eigen::Vector3f& world) const;
};

/// Shown points inside the box (depth plays no part: a box selects through the cloud).
Selection selectInBox(const PointSet& points, const SelectionBox& box);

}  // namespace ghostlab::select
