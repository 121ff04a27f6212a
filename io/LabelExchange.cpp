#include "io/LabelExchange.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "io/LabelFile.h"
#include "io/PcdHeader.h"
#include "io/PcdReader.h"
#include "io/PcdWriter.h"
#include "io/PointTable.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

namespace {

template <class T>
T readAs(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

/// The label value of one record as a signed 64-bit integer; false for a float that is no
/// whole number.
bool labelValue(const std::uint8_t* p, FieldType type, std::int64_t& out) {
  switch (type) {
    case FieldType::Int8: out = readAs<std::int8_t>(p); return true;
    case FieldType::UInt8: out = readAs<std::uint8_t>(p); return true;
    case FieldType::Int16: out = readAs<std::int16_t>(p); return true;
    case FieldType::UInt16: out = readAs<std::uint16_t>(p); return true;
    case FieldType::Int32: out = readAs<std::int32_t>(p); return true;
    case FieldType::UInt32: out = readAs<std::uint32_t>(p); return true;
    case FieldType::Float32: {
      const float f = readAs<float>(p);
      if (!(std::floor(f) == f) || !(std::abs(f) < 4.3e9f)) return false;
      out = std::int64_t(f);
      return true;
    }
    case FieldType::Float64: {
      const double d = readAs<double>(p);
      if (!(std::floor(d) == d) || !(std::abs(d) < 4.3e9)) return false;
      out = std::int64_t(d);
      return true;
    }
  }
  return false;
}

}  // namespace

LabelFileFormat labelFormatOf(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".pcd") return LabelFileFormat::Pcd;
  if (ext == ".label") return LabelFileFormat::SemanticKitti;
  throw std::runtime_error(file.string() + ": unknown label file type \"" + ext +
                           "\" (use .pcd for a PCD with a label field or .label for SemanticKITTI)");
}

void exportLabelsPcd(const fs::path& file, const FusedCloud& cloud, const LabelLayer& labels,
                     const LabelClasses& classes) {
  if (labels.size() != cloud.size())
    throw std::invalid_argument(file.string() + ": " + std::to_string(labels.size()) + " labels for a cloud of " +
                                std::to_string(cloud.size()) + " points");
  const std::vector<std::uint32_t> values = labelValuesOf(labels, classes);
  PointTable t;
  t.addField("x", FieldType::Float32);
  t.addField("y", FieldType::Float32);
  t.addField("z", FieldType::Float32);
  t.addField("label", FieldType::UInt32);
  t.resize(cloud.size());
  const PointField& lab = t.fields[3];
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    std::memcpy(t.data.data() + i * t.pointStep, cloud.xyz.data() + 3 * i, 3 * sizeof(float));
    t.set(i, lab, values[i]);
  }
  writeBinaryPcdAtomically(file, t);
}

LabelLayer importLabelsPcd(const fs::path& file, std::size_t expectedPoints, const LabelClasses& classes) {
  const PointTable t = readPcd(file);
  const PointField* f = t.field("label");
  if (!f) throw std::runtime_error(file.string() + ": has no \"label\" field");
  if (t.size() != expectedPoints)
    throw std::runtime_error(file.string() + ": " + std::to_string(t.size()) + " labels for a session of " +
                             std::to_string(expectedPoints) + " points");
  std::vector<std::uint32_t> values(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::int64_t v = 0;
    const bool whole = labelValue(t.data.data() + i * t.pointStep + f->offset, f->type, v);
    // SemanticKITTI packs an instance id above the low 16 bits; the class is the low 16.
    if (!whole || v < 0 || v > std::int64_t(0xFFFFFFFFu))
      throw std::runtime_error(file.string() + ": label of point " + std::to_string(i) +
                               " is no label (a whole number 0..2^32-1)");
    values[i] = std::uint32_t(v);
  }
  return labelLayerOf(values, classes);
}

void exportLabels(const fs::path& file, const FusedCloud& cloud, const LabelLayer& labels,
                  const LabelClasses& classes) {
  if (labelFormatOf(file) == LabelFileFormat::Pcd) return exportLabelsPcd(file, cloud, labels, classes);
  if (labels.size() != cloud.size())
    throw std::invalid_argument(file.string() + ": " + std::to_string(labels.size()) + " labels for a cloud of " +
                                std::to_string(cloud.size()) + " points");
  writeLabelFile(file, labels, classes);
}

std::size_t labelCountOf(const fs::path& file) {
  if (labelFormatOf(file) == LabelFileFormat::Pcd) return readPcdHeader(file).points;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error(file.string() + ": no such label file");
  const auto bytes = fs::file_size(file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot read its size: " + ec.message());
  return std::size_t(bytes / 4);
}

LabelLayer importLabels(const fs::path& file, std::size_t expectedPoints, const LabelClasses& classes) {
  if (labelFormatOf(file) == LabelFileFormat::Pcd) return importLabelsPcd(file, expectedPoints, classes);
  return readLabelFile(file, expectedPoints, classes);
}

}  // namespace ghostlab::io
