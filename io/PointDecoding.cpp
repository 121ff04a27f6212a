#include "io/PointDecoding.h"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ghostlab::io {

namespace {

template <class T>
T load(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

double numberAt(const std::uint8_t* p, FieldType t) {
  switch (t) {
    case FieldType::Int8: return load<std::int8_t>(p);
    case FieldType::UInt8: return load<std::uint8_t>(p);
    case FieldType::Int16: return load<std::int16_t>(p);
    case FieldType::UInt16: return load<std::uint16_t>(p);
    case FieldType::Int32: return load<std::int32_t>(p);
    case FieldType::UInt32: return load<std::uint32_t>(p);
    case FieldType::Float32: return load<float>(p);
    case FieldType::Float64: return load<double>(p);
  }
  return 0;
}

float floatAt(const std::uint8_t* p, FieldType t) {
  if (t == FieldType::Float32) return load<float>(p);  // exact, and the common case
  return float(numberAt(p, t));
}

const PointField* firstOf(const PointTable& t, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (const PointField* f = t.field(n)) return f;
  return nullptr;
}

}  // namespace

DecodedPoints decodePoints(const PointTable& t, const std::filesystem::path& file) {
  const PointField* fx = t.field("x");
  const PointField* fy = t.field("y");
  const PointField* fz = t.field("z");
  if (!fx || !fy || !fz) throw std::runtime_error(file.string() + ": has no x, y and z fields");
  for (const PointField* f : {fx, fy, fz})
    if (f->offset + sizeOf(f->type) > t.pointStep)
      throw std::runtime_error(file.string() + ": field '" + f->name + "' lies outside the point record");

  const PointField* packed = firstOf(t, {"rgb", "rgba"});
  if (packed && sizeOf(packed->type) != 4) packed = nullptr;
  const PointField* fr = packed ? nullptr : firstOf(t, {"r", "red"});
  const PointField* fg = packed ? nullptr : firstOf(t, {"g", "green"});
  const PointField* fb = packed ? nullptr : firstOf(t, {"b", "blue"});
  const bool separate = fr && fg && fb;
  const bool colour = packed || separate;
  const PointField* fi = t.field("intensity");
  const PointField* fl = t.field("label");

  const std::size_t n = t.size();
  if (t.data.size() < n * t.pointStep)
    throw std::runtime_error(file.string() + ": point data is shorter than its header says");
  DecodedPoints out;
  out.points.reserve(n, colour, fi != nullptr);
  if (fl) out.labels.reserve(n);
  const std::uint8_t* rec = t.data.data();
  for (std::size_t i = 0; i < n; ++i, rec += t.pointStep) {
    const float x = floatAt(rec + fx->offset, fx->type);
    const float y = floatAt(rec + fy->offset, fy->type);
    const float z = floatAt(rec + fz->offset, fz->type);
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      ++out.droppedInvalid;
      continue;
    }
    out.points.xyz.insert(out.points.xyz.end(), {x, y, z});
    if (packed) {
      const std::uint32_t v = load<std::uint32_t>(rec + packed->offset);  // float-packed or uint32: same bits
      out.points.rgb.insert(out.points.rgb.end(),
                            {std::uint8_t((v >> 16) & 0xFF), std::uint8_t((v >> 8) & 0xFF), std::uint8_t(v & 0xFF)});
    } else if (separate) {
      auto channel = [&](const PointField* f) {
        const double v = numberAt(rec + f->offset, f->type);
        // Float channels in [0, 1] are scaled; integer channels are 0..255.
        const double s = (f->type == FieldType::Float32 || f->type == FieldType::Float64) ? v * 255.0 : v;
        return std::uint8_t(std::lround(std::fmin(255.0, std::fmax(0.0, s))));
      };
      out.points.rgb.insert(out.points.rgb.end(), {channel(fr), channel(fg), channel(fb)});
    }
    if (fi) out.points.intensity.push_back(floatAt(rec + fi->offset, fi->type));
    if (fl) {
      // A label is a whole number that fits 32 bits (SemanticKITTI's); a float field can hold
      // anything else, which no cast may take.
      const double v = numberAt(rec + fl->offset, fl->type);
      if (!(v >= 0.0 && v <= 4294967295.0 && v == std::floor(v))) {
        std::ostringstream what;
        what << file.string() << ": point " << i << ": label " << v << " is not a whole number from 0 to 4294967295";
        throw std::runtime_error(what.str());
      }
      out.labels.push_back(std::uint32_t(v));
    }
  }
  return out;
}

}  // namespace ghostlab::io
