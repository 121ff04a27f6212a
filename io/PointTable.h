#pragma once
// A point cloud as the files hold it: records of named, typed fields (PCL's
// PCLPointCloud2 layout, without PCL in the header). Readers fill one, writers write one,
// and PointDecoding turns one into a frame's points.
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace ghostlab::io {

/// Field types, numbered as PCL's pcl::PCLPointField does.
enum class FieldType : std::uint8_t { Int8 = 1, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

constexpr std::size_t sizeOf(FieldType t) {
  switch (t) {
    case FieldType::Int8: case FieldType::UInt8: return 1;
    case FieldType::Int16: case FieldType::UInt16: return 2;
    case FieldType::Int32: case FieldType::UInt32: case FieldType::Float32: return 4;
    case FieldType::Float64: return 8;
  }
  return 0;
}

struct PointField {
  std::string name;
  std::uint32_t offset = 0;  // bytes from the start of a record
  FieldType type = FieldType::Float32;
  std::uint32_t count = 1;   // values per point
};

struct PointTable {
  std::uint32_t width = 0, height = 1;  // height > 1: organized (an image of points)
  std::uint32_t pointStep = 0;          // bytes per record
  std::vector<PointField> fields;
  std::vector<std::uint8_t> data;       // width * height records, little-endian
  /// Acquisition viewpoint (PCD VIEWPOINT: sensor origin and orientation).
  Eigen::Isometry3d viewpoint = Eigen::Isometry3d::Identity();

  std::size_t size() const { return std::size_t(width) * height; }
  const PointField* field(std::string_view name) const {
    for (const PointField& f : fields)
      if (f.name == name) return &f;
    return nullptr;
  }
  /// Appends a field at the end of the record (before resize()).
  void addField(std::string name, FieldType type, std::uint32_t count = 1) {
    fields.push_back({std::move(name), pointStep, type, count});
    pointStep += std::uint32_t(sizeOf(type) * count);
  }
  /// An unorganized table of n zeroed records.
  void resize(std::size_t n) {
    width = std::uint32_t(n);
    height = 1;
    data.assign(n * pointStep, 0);
  }
  template <class T>
  void set(std::size_t i, const PointField& f, T value) {
    std::memcpy(data.data() + i * pointStep + f.offset, &value, sizeof(T));
  }
};

}  // namespace ghostlab::io
