#include "core/select/BoxSelection.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace ghostlab::select {

SelectionBox SelectionBox::fromAligned(const Eigen::AlignedBox3f& box) {
  SelectionBox b;
  if (box.isEmpty()) return b;
  b.pose = Eigen::Translation3f(box.center()) * Eigen::Isometry3f::Identity();
  b.halfSize = 0.5f * box.sizes();
  return b;
}

bool SelectionBox::contains(const Eigen::Vector3f& world) const {
  const Eigen::Vector3f local = pose.inverse(Eigen::Isometry) * world;
  return (local.array().abs() <= halfSize.array()).all();
}

Selection selectInBox(const PointSet& points, const SelectionBox& box) {
  std::vector<std::uint8_t> bits(points.count, 0);
  const Eigen::Isometry3f toBox = box.pose.inverse(Eigen::Isometry);
  const Eigen::Matrix3f R = toBox.linear();
  const Eigen::Vector3f t = toBox.translation();
  const Eigen::Vector3f h = box.halfSize;
  std::uint8_t* out = bits.data();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.count, 1 << 14),
                    [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t i = r.begin(); i < r.end(); ++i) {
      const Eigen::Vector3f l = R * Eigen::Map<const Eigen::Vector3f>(points.xyz + 3 * i) + t;
      out[i] = std::uint8_t((std::abs(l.x()) <= h.x()) & (std::abs(l.y()) <= h.y()) &
                            (std::abs(l.z()) <= h.z()) & points.isShown(i));
    }
  });
  return Selection::fromBits(std::move(bits));
}

}  // namespace ghostlab::select
