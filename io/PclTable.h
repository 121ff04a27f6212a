#pragma once
// PointTable <-> pcl::PCLPointCloud2 conversion, for the io/ .cpp files that use PCL.
// Include only from .cpp files (it pulls in PCL headers).
#include <pcl/PCLPointCloud2.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "io/PointTable.h"

namespace ghostlab::io {

/// Moves the cloud's data into a table; throws std::runtime_error naming `file` for
/// big-endian data or a field type GhostLab does not read.
inline PointTable tableFromPcl(pcl::PCLPointCloud2&& cloud, const Eigen::Vector4f& origin,
                               const Eigen::Quaternionf& orientation, const std::filesystem::path& file) {
  if (cloud.is_bigendian) throw std::runtime_error(file.string() + ": big-endian point data is not supported");
  PointTable t;
  t.width = cloud.width;
  t.height = cloud.height;
  t.pointStep = cloud.point_step;
  for (const auto& f : cloud.fields) {
    if (f.datatype < 1 || f.datatype > 8)
      throw std::runtime_error(file.string() + ": field '" + f.name + "' has an unsupported type (" +
                               std::to_string(int(f.datatype)) + ")");
    t.fields.push_back({f.name, f.offset, FieldType(f.datatype), f.count});
  }
  if (cloud.data.size() < t.size() * t.pointStep)
    throw std::runtime_error(file.string() + ": holds " + std::to_string(cloud.data.size()) + " bytes of points, expected " +
                             std::to_string(t.size() * t.pointStep));
  t.data = std::move(cloud.data);
  t.viewpoint = Eigen::Isometry3d::Identity();
  t.viewpoint.translation() = origin.head<3>().cast<double>();
  Eigen::Quaterniond q = orientation.cast<double>();
  if (q.norm() > 1e-12) t.viewpoint.linear() = q.normalized().toRotationMatrix();
  return t;
}

}  // namespace ghostlab::io
