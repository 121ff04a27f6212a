#include "io/ros/PointCloudDecoder.h"

#include <cmath>
#include <cstring>
#include <optional>

namespace ghostlab::io {

std::size_t fieldTypeSize(std::uint8_t t) { return sizeOf(FieldType(t)); }  // 0 for a code it does not name

const char* toString(CloudFault f) {
  switch (f) {
    case CloudFault::MissingField: return "missing field";
    case CloudFault::BadPointStep: return "wrong point_step";
    case CloudFault::SizeMismatch: return "data size mismatch";
    case CloudFault::BigEndian: return "big-endian";
    case CloudFault::BadFieldType: return "bad field type";
  }
  return "?";
}

namespace {

template <class T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

double readNumber(const std::uint8_t* p, std::uint8_t type) {
  switch (type) {
    case 1: return load<std::int8_t>(p);
    case 2: return load<std::uint8_t>(p);
    case 3: return load<std::int16_t>(p);
    case 4: return load<std::uint16_t>(p);
    case 5: return load<std::int32_t>(p);
    case 6: return load<std::uint32_t>(p);
    case 7: return load<float>(p);
    case 8: return load<double>(p);
    default: return 0;
  }
}

const CloudField* findField(const CloudView& c, const char* name) {
  for (const CloudField& f : c.fields)
    if (f.name == name) return &f;
  return nullptr;
}

}  // namespace

DecodedCloud decodePointCloud(const CloudView& c) {
  if (c.bigEndian)
    throw CloudError(CloudFault::BigEndian, "big-endian PointCloud2 data is not supported");
  const CloudField* fx = findField(c, "x");
  const CloudField* fy = findField(c, "y");
  const CloudField* fz = findField(c, "z");
  for (auto [f, n] : {std::pair{fx, "x"}, std::pair{fy, "y"}, std::pair{fz, "z"}})
    if (!f) throw CloudError(CloudFault::MissingField, std::string("PointCloud2 has no '") + n + "' field");
  for (const CloudField& f : c.fields) {
    const std::size_t sz = fieldTypeSize(f.datatype);
    if (sz == 0)
      throw CloudError(CloudFault::BadFieldType, "PointCloud2 field '" + f.name + "' has unknown datatype " +
                                                     std::to_string(int(f.datatype)));
    if (std::size_t(f.offset) + sz * std::max<std::uint32_t>(f.count, 1) > c.pointStep)
      throw CloudError(CloudFault::BadPointStep,
                       "PointCloud2 point_step " + std::to_string(c.pointStep) + " is too small for field '" +
                           f.name + "' at offset " + std::to_string(f.offset));
  }
  if (fx->datatype != fy->datatype || fx->datatype != fz->datatype ||
      (fx->datatype != 7 && fx->datatype != 8))
    throw CloudError(CloudFault::BadFieldType, "PointCloud2 x/y/z must all be float32 or all float64");
  const std::uint64_t rowBytes = std::uint64_t(c.width) * c.pointStep;
  if (c.rowStep < rowBytes)
    throw CloudError(CloudFault::BadPointStep, "PointCloud2 row_step " + std::to_string(c.rowStep) +
                                                   " is less than width * point_step = " + std::to_string(rowBytes));
  const std::uint64_t expected = std::uint64_t(c.height) * c.rowStep;
  if (c.dataSize != expected)
    throw CloudError(CloudFault::SizeMismatch, "PointCloud2 data has " + std::to_string(c.dataSize) +
                                                   " bytes, height * row_step = " + std::to_string(expected));

  const CloudField* frgb = findField(c, "rgb");
  if (!frgb) frgb = findField(c, "rgba");
  if (frgb && fieldTypeSize(frgb->datatype) != 4) frgb = nullptr;  // packed colour is 4 bytes
  const CloudField* fr = findField(c, "r");
  const CloudField* fg = findField(c, "g");
  const CloudField* fb = findField(c, "b");
  const bool splitRgb = !frgb && fr && fg && fb;
  const CloudField* fi = findField(c, "intensity");
  // GhostLab's truth codes travel as a uint8 "label"; wider label fields (SemanticKITTI
  // classes and the like) are not ghost codes and are ignored.
  const CloudField* fl = findField(c, "label");
  if (fl && fl->datatype != std::uint8_t(FieldType::UInt8)) fl = nullptr;
  const bool colour = frgb || splitRgb;

  DecodedCloud out;
  const std::size_t n = std::size_t(c.width) * c.height;
  if (n == 0) return out;  // (a width of 0 and a height of 4 billion would loop over empty rows)
  out.points.xyz.resize(3 * n);
  float* xyz = out.points.xyz.data();
  if (colour) out.points.rgb.resize(3 * n);
  if (fi) out.points.intensity.resize(n);
  if (fl) out.labels.resize(n);
  std::size_t kept = 0;
  const bool f64 = fx->datatype == 8;
  for (std::uint32_t row = 0; row < c.height; ++row) {
    const std::uint8_t* rp = c.data + std::size_t(row) * c.rowStep;
    for (std::uint32_t col = 0; col < c.width; ++col) {
      const std::uint8_t* p = rp + std::size_t(col) * c.pointStep;
      float x, y, z;
      if (f64) {
        x = float(load<double>(p + fx->offset));
        y = float(load<double>(p + fy->offset));
        z = float(load<double>(p + fz->offset));
      } else {
        x = load<float>(p + fx->offset);
        y = load<float>(p + fy->offset);
        z = load<float>(p + fz->offset);
      }
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
        ++out.droppedInvalid;
        continue;
      }
      xyz[3 * kept] = x;
      xyz[3 * kept + 1] = y;
      xyz[3 * kept + 2] = z;
      if (frgb) {
        const std::uint32_t bits = load<std::uint32_t>(p + frgb->offset);
        std::uint8_t* d = out.points.rgb.data() + 3 * kept;
        d[0] = std::uint8_t(bits >> 16);
        d[1] = std::uint8_t(bits >> 8);
        d[2] = std::uint8_t(bits);
      } else if (splitRgb) {
        std::uint8_t* d = out.points.rgb.data() + 3 * kept;
        d[0] = std::uint8_t(readNumber(p + fr->offset, fr->datatype));
        d[1] = std::uint8_t(readNumber(p + fg->offset, fg->datatype));
        d[2] = std::uint8_t(readNumber(p + fb->offset, fb->datatype));
      }
      if (fi) out.points.intensity[kept] = float(readNumber(p + fi->offset, fi->datatype));
      if (fl) out.labels[kept] = LabelCode(readNumber(p + fl->offset, fl->datatype));
      ++kept;
    }
  }
  out.points.xyz.resize(3 * kept);
  if (colour) out.points.rgb.resize(3 * kept);
  if (fi) out.points.intensity.resize(kept);
  if (fl) out.labels.resize(kept);
  return out;
}

}  // namespace ghostlab::io
