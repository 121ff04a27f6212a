#pragma once
// Decodes the bytes of a sensor_msgs/PointCloud2 in any field layout into a PointBuffer:
// x y z (float32 or float64), packed rgb/rgba (float32 or uint32 bits 0x00RRGGBB), separate
// r g b bytes, intensity (any numeric type) and a per-point uint8 "label" (GhostLab's
// truth codes). Points with a non-finite coordinate (organized clouds pad with NaN) are dropped
// and counted. Plain C++: no ROS headers, so it is tested and used without a master.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/model/Labels.h"
#include "core/model/PointBuffer.h"
#include "io/PointTable.h"

namespace ghostlab::io {

// sensor_msgs/PointField's datatypes are numbered as PCL's: FieldType (io/PointTable.h).
/// Size in bytes of one element, 0 for an unknown code.
std::size_t fieldTypeSize(std::uint8_t datatype);

struct CloudField {
  std::string name;
  std::uint32_t offset = 0;
  std::uint8_t datatype = 7;
  std::uint32_t count = 1;
};

/// A PointCloud2's layout and its bytes (not owned).
struct CloudView {
  std::uint32_t height = 1, width = 0;
  std::vector<CloudField> fields;
  bool bigEndian = false;
  std::uint32_t pointStep = 0, rowStep = 0;
  const std::uint8_t* data = nullptr;
  std::size_t dataSize = 0;
};

/// Why a cloud was refused.
enum class CloudFault : std::uint8_t { MissingField, BadPointStep, SizeMismatch, BigEndian, BadFieldType };
const char* toString(CloudFault f);

struct CloudError : std::runtime_error {
  CloudError(CloudFault f, const std::string& what) : std::runtime_error(what), fault(f) {}
  CloudFault fault;
};

struct DecodedCloud {
  PointBuffer points;               // finite points only
  std::vector<LabelCode> labels;    // one per kept point when the cloud has a "label" field
  std::size_t droppedInvalid = 0;   // points dropped for a non-finite coordinate
};

/// Checks the layout against the byte count and decodes. Throws CloudError (a
/// std::runtime_error) saying what is wrong: big-endian data, a missing x/y/z field, a
/// field of unknown type, a point_step or row_step too small for the fields, or a data
/// size that is not height * row_step.
DecodedCloud decodePointCloud(const CloudView& cloud);

}  // namespace ghostlab::io
