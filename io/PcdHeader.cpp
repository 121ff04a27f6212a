#include "io/PcdHeader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ghostlab::io {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxHeaderBytes = 1 << 20;

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream s(line);
  std::string t;
  while (s >> t) w.push_back(t);
  return w;
}

/// What a message quotes of a file's bytes: at most 32, each not printable as \xNN (a
/// binary file's NUL would otherwise end the message).
std::string quoted(const std::string& bytes) {
  std::string out;
  for (unsigned char c : bytes.substr(0, 32)) {
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char b[5];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    }
  }
  return out;
}

bool parseUnsigned(const std::string& s, std::size_t& out) {
  const char* end = s.data() + s.size();
  auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

bool parseDouble(const std::string& s, double& out) {
  const char* end = s.data() + s.size();
  auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end;
}

FieldType fieldType(char type, std::size_t size, bool& ok) {
  ok = true;
  if (type == 'F') {
    if (size == 4) return FieldType::Float32;
    if (size == 8) return FieldType::Float64;
  } else if (type == 'I' || type == 'U') {
    const bool u = type == 'U';
    if (size == 1) return u ? FieldType::UInt8 : FieldType::Int8;
    if (size == 2) return u ? FieldType::UInt16 : FieldType::Int16;
    if (size == 4) return u ? FieldType::UInt32 : FieldType::Int32;
  }
  ok = false;
  return FieldType::Float32;
}

char typeLetter(FieldType t) {
  switch (t) {
    case FieldType::Float32: case FieldType::Float64: return 'F';
    case FieldType::Int8: case FieldType::Int16: case FieldType::Int32: return 'I';
    default: return 'U';
  }
}

/// The value of an ascii data word for a field of type `t`, or the reason it is not one.
/// Floats take what PCL writes ("nan", "inf", "-1.5e-3"); whole-number fields take only
/// whole numbers inside their type's range (PCL itself reads "five" as 0 without a word).
std::string asciiValueProblem(const std::string& word, FieldType t) {
  const std::string s = !word.empty() && word[0] == '+' ? word.substr(1) : word;
  const char* end = s.data() + s.size();
  if (t == FieldType::Float32 || t == FieldType::Float64) {
    double v = 0;
    const auto r = std::from_chars(s.data(), end, v);
    if (r.ec == std::errc::result_out_of_range) return "is out of range";
    if (r.ec != std::errc() || r.ptr != end || s.empty()) return "is not a number";
    return {};
  }
  long long v = 0;
  const auto r = std::from_chars(s.data(), end, v);
  if (r.ec != std::errc() || r.ptr != end || s.empty()) {
    double d = 0;
    const auto rd = std::from_chars(s.data(), end, d);
    return rd.ec == std::errc() && rd.ptr == end && !s.empty() ? "is not a whole number" : "is not a number";
  }
  long long lo = 0, hi = 0;
  switch (t) {
    case FieldType::Int8: lo = -128, hi = 127; break;
    case FieldType::Int16: lo = -32768, hi = 32767; break;
    case FieldType::Int32: lo = -2147483648LL, hi = 2147483647LL; break;
    case FieldType::UInt8: hi = 255; break;
    case FieldType::UInt16: hi = 65535; break;
    default: hi = 4294967295LL; break;
  }
  if (v < lo || v > hi) return "is out of range for its type";
  return {};
}

const char* typeName(FieldType t) {
  switch (t) {
    case FieldType::Float32: return "F 4";
    case FieldType::Float64: return "F 8";
    case FieldType::Int8: return "I 1";
    case FieldType::Int16: return "I 2";
    case FieldType::Int32: return "I 4";
    case FieldType::UInt8: return "U 1";
    case FieldType::UInt16: return "U 2";
    default: return "U 4";
  }
}

/// Refuses an ascii body whose first line PCL would read as one more header line. PCL's
/// header ends at the first line that is neither empty, a comment, nor one beginning with a
/// keyword (by prefix: "DATAILED" is a DATA line to it), so header lines after DATA redefine
/// the fields PCL then reads the body with, where this header was checked without them (a
/// fuzz finding: "COUNT ... 42949672951" after a DATA line made PCL allocate 64 GB). A binary
/// body is read here, not by PCL, and may begin with any bytes.
template <class Fail>
void checkNoHeaderAfterData(std::istream& in, int lineNo, const Fail& fail) {
  static const char* const kPclKeywords[] = {"#", "VERSION", "FIELDS", "COLUMNS", "SIZE", "TYPE", "COUNT",
                                             "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  const std::streampos start = in.tellg();
  std::string line;
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.empty()) continue;  // (PCL skips only a line with nothing in it)
    const std::vector<std::string> w = splitWords(line);
    if (!w.empty())
      for (const char* k : kPclKeywords)
        if (w[0].rfind(k, 0) == 0)
          throw fail("line " + std::to_string(lineNo) + " ('" + quoted(w[0]) +
                     "') after the DATA line is a header line to PCL, which would read the points by it");
    break;
  }
  in.clear();
  in.seekg(start);
}

/// Checks the ascii body after the DATA line (file line `lineNo`): at least `points` data
/// lines, each with one value per field element, each value one its field's type can hold.
/// A bad value is named by the file's line and column (1-based, as editors count them).
template <class Fail>
void checkAsciiBody(std::istream& in, const PcdHeader& h, int lineNo, const Fail& fail) {
  struct Slot {
    const PointField* field;
    std::uint32_t element;
  };
  std::vector<Slot> slots;
  for (const PointField& f : h.fields)
    for (std::uint32_t e = 0; e < f.count; ++e) slots.push_back({&f, e});
  std::size_t lines = 0;
  std::string line;
  while (lines < h.points && std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string at = "line " + std::to_string(lineNo);
    std::size_t pos = 0, n = 0;
    std::vector<std::pair<std::string, std::size_t>> words;  // word, 0-based column
    while (true) {
      pos = line.find_first_not_of(" \t", pos);
      if (pos == std::string::npos) break;
      const std::size_t stop = std::min(line.find_first_of(" \t", pos), line.size());
      words.emplace_back(line.substr(pos, stop - pos), pos);
      pos = stop;
    }
    if (words.empty()) continue;
    if (words.size() != slots.size())
      throw fail(at + ": ascii data line " + std::to_string(lines + 1) + " has " + std::to_string(words.size()) +
                 " values, expected " + std::to_string(slots.size()));
    for (const auto& [word, column] : words) {
      const Slot& slot = slots[n++];
      const std::string problem = asciiValueProblem(word, slot.field->type);
      if (problem.empty()) continue;
      std::string field = slot.field->name;
      if (slot.field->count > 1) field += "[" + std::to_string(slot.element) + "]";
      throw fail(at + ", column " + std::to_string(column + 1) + ": '" + quoted(word) + "' " + problem + " (field " +
                 field + ", TYPE " + typeName(slot.field->type) + ", point " + std::to_string(lines + 1) + ")");
    }
    ++lines;
  }
  if (lines < h.points)
    throw fail("truncated: the header promises " + std::to_string(h.points) + " points but the file has " +
               std::to_string(lines) + " data lines");
}

}  // namespace

PcdHeader readPcdHeader(const fs::path& file) {
  const std::string name = file.string();
  auto fail = [&](const std::string& what) -> std::runtime_error {
    return std::runtime_error(name + ": " + what);
  };
  std::error_code ec;
  if (!fs::exists(file, ec)) throw fail("no such file");
  if (!fs::is_regular_file(file, ec)) throw fail("is not a regular file");
  const std::size_t fileSize = fs::file_size(file, ec);
  if (ec) throw fail("cannot read its size: " + ec.message());
  if (fileSize == 0) throw fail("is empty (not a PCD file)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw fail("cannot open for reading");

  PcdHeader h;
  std::vector<std::string> names, sizes, types, counts;
  bool haveWidth = false, haveHeight = false, havePoints = false, haveData = false, haveVersion = false;
  std::size_t offset = 0;
  int lineNo = 0;
  std::string line;
  while (!haveData && std::getline(in, line)) {
    ++lineNo;
    offset += line.size() + 1;
    if (offset > kMaxHeaderBytes) throw fail("no DATA line in the first 1 MB (not a PCD file?)");
    const bool empty = line.empty();
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // A comment is a line whose first word begins with '#', as PCL reads it: a '#' further on
    // is part of the line (PCL takes "COUNT #0 1" as a COUNT of '#0', not a COUNT of none).
    std::vector<std::string> w = splitWords(line);
    // PCL skips only a line with nothing in it: one of white space alone (a lone '\r' too)
    // ends its header there, with nothing read (a fuzz finding: a first line " " made PCL
    // read the body by no fields, a SEGV). And it splits words at spaces, tabs and '\r'
    // only, where a vertical tab or form feed would split them here. Both are refused, so
    // PCL reads the header this check read.
    if (w.empty() && !empty)
      throw fail("header line " + std::to_string(lineNo) + " holds only white space (PCL's reader would end the header there)");
    if (line.find_first_of("\v\f") != std::string::npos)
      throw fail("header line " + std::to_string(lineNo) + " has a vertical tab or form feed (PCL's reader does not split words there)");
    if (w.empty() || w[0][0] == '#') continue;
    const std::string key = w[0];
    w.erase(w.begin());
    const std::string where = "header line " + std::to_string(lineNo) + " (" + key + ")";
    if (key == "VERSION") {
      haveVersion = true;
    } else if (key == "FIELDS" || key == "COLUMNS") {
      names = w;
    } else if (key == "SIZE") {
      sizes = w;
    } else if (key == "TYPE") {
      types = w;
    } else if (key == "COUNT") {
      counts = w;
    } else if (key == "WIDTH" || key == "HEIGHT" || key == "POINTS") {
      std::size_t v = 0;
      if (w.size() != 1 || !parseUnsigned(w[0], v)) throw fail(where + ": expected one whole number");
      if (key == "WIDTH") {
        if (v > 0xFFFFFFFFu) throw fail(where + ": too large");
        h.width = std::uint32_t(v), haveWidth = true;
      } else if (key == "HEIGHT") {
        if (v > 0xFFFFFFFFu) throw fail(where + ": too large");
        h.height = std::uint32_t(v), haveHeight = true;
      } else {
        h.points = v, havePoints = true;
      }
    } else if (key == "VIEWPOINT") {
      double v[7];
      if (w.size() != 7) throw fail(where + ": expected 7 numbers (tx ty tz qw qx qy qz)");
      for (int i = 0; i < 7; ++i)
        if (!parseDouble(w[std::size_t(i)], v[i]) || !std::isfinite(v[i])) throw fail(where + ": '" + w[std::size_t(i)] + "' is not a number");
      Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
      if (q.norm() < 1e-12) throw fail(where + ": the orientation quaternion is zero");
      h.viewpoint = Eigen::Isometry3d::Identity();
      h.viewpoint.linear() = q.normalized().toRotationMatrix();
      h.viewpoint.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
    } else if (key == "DATA") {
      if (w.size() != 1) throw fail(where + ": expected ascii, binary or binary_compressed");
      if (w[0] == "ascii") h.encoding = PcdEncoding::Ascii;
      else if (w[0] == "binary") h.encoding = PcdEncoding::Binary;
      else if (w[0] == "binary_compressed") h.encoding = PcdEncoding::BinaryCompressed;
      else throw fail(where + ": unknown encoding '" + w[0] + "'");
      haveData = true;
    } else if (lineNo > 1 && in.eof()) {
      // A line the file's end cut short ("TYP" of "TYPE"): say so, not "unknown keyword".
      throw fail("truncated: the file ends inside its header, at line " + std::to_string(lineNo) + " ('" + quoted(key) + "')");
    } else {
      throw fail(lineNo == 1 ? "does not start with a PCD header (found '" + quoted(key) + "')"
                             : where + ": unknown header keyword");
    }
  }
  if (!haveData) throw fail(haveVersion || !names.empty() ? "header ends without a DATA line (truncated?)"
                                                          : "is not a PCD file (no header)");
  if (names.empty()) throw fail("header has no FIELDS");
  if (sizes.size() != names.size())
    throw fail("header lists " + std::to_string(names.size()) + " FIELDS but " + std::to_string(sizes.size()) + " SIZE values");
  if (types.size() != names.size())
    throw fail("header lists " + std::to_string(names.size()) + " FIELDS but " + std::to_string(types.size()) + " TYPE values");
  if (!counts.empty() && counts.size() != names.size())
    throw fail("header lists " + std::to_string(names.size()) + " FIELDS but " + std::to_string(counts.size()) + " COUNT values");
  if (!haveWidth) throw fail("header has no WIDTH");
  if (!havePoints) {
    if (!haveHeight) h.height = 1;
    h.points = std::size_t(h.width) * h.height;
  }
  if (!haveHeight) h.height = h.width > 0 ? std::uint32_t(h.points / h.width) : 1;
  if (std::size_t(h.width) * h.height != h.points)
    throw fail("header says WIDTH " + std::to_string(h.width) + " x HEIGHT " + std::to_string(h.height) +
               " but POINTS " + std::to_string(h.points));

  // A record of more than 16 MB (a COUNT of 10^17 from a damaged header) is refused here:
  // it would overflow the record's offsets and make the ascii check count words for minutes
  // (found by fuzzing: tests/fuzz/regressions/pcd).
  constexpr std::uint64_t kMaxRecordBytes = 1u << 24;
  std::uint64_t step = 0;
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::size_t size = 0, count = 1;
    if (!parseUnsigned(sizes[i], size)) throw fail("SIZE of field '" + names[i] + "' is '" + sizes[i] + "', not a number");
    if (!counts.empty() && (!parseUnsigned(counts[i], count) || count == 0))
      throw fail("COUNT of field '" + names[i] + "' is '" + counts[i] + "', not a positive number");
    // (A header without COUNT lines has a count of 1 each: the message names the values, not
    // the COUNT line's words, which a fuzz finding showed absent.)
    if (count > kMaxRecordBytes || size > kMaxRecordBytes || step + std::uint64_t(size) * count > kMaxRecordBytes)
      throw fail("field '" + names[i] + "' has SIZE " + sizes[i] + " and COUNT " + std::to_string(count) +
                 ": a point of more than 16 MB");
    if (types[i].size() != 1) throw fail("TYPE of field '" + names[i] + "' is '" + types[i] + "' (expected F, I or U)");
    bool ok = false;
    const FieldType t = fieldType(types[i][0], size, ok);
    if (!ok) throw fail("field '" + names[i] + "' has unsupported TYPE " + types[i] + " SIZE " + sizes[i]);
    h.fields.push_back({names[i], std::uint32_t(step), t, std::uint32_t(count)});
    step += std::uint64_t(size) * count;
  }
  h.pointStep = std::uint32_t(step);
  h.dataOffset = offset;

  const std::size_t body = fileSize >= offset ? fileSize - offset : 0;
  // points * step, where it does not overflow (WIDTH and HEIGHT of 4 billion each).
  const bool overflows = h.pointStep != 0 && h.points > SIZE_MAX / h.pointStep;
  const std::size_t need = overflows ? SIZE_MAX : h.points * h.pointStep;
  if (h.encoding == PcdEncoding::Binary) {
    if (body < need)
      throw fail("truncated: the header promises " + std::to_string(h.points) + " points (" + std::to_string(need) +
                 " bytes) but the file holds " + std::to_string(body) + " bytes of data");
  } else if (h.encoding == PcdEncoding::BinaryCompressed) {
    if (h.points > 0) {
      unsigned char sz[8];
      if (body < 8 || !in.read(reinterpret_cast<char*>(sz), 8)) throw fail("truncated: binary_compressed data has no size words");
      auto u32 = [](const unsigned char* b) {
        return std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
      };
      const std::size_t compressed = u32(sz), uncompressed = u32(sz + 4);
      if (uncompressed != need)
        throw fail("binary_compressed data unpacks to " + std::to_string(uncompressed) + " bytes but the header needs " +
                   std::to_string(need));
      // LZF turns at most 3 bytes into 264: a block that claims more than 100x its size is
      // damaged, and PCL would allocate the claim first (found by fuzzing: 805 MB from a
      // 300-byte file, tests/fuzz/regressions/label_pcd).
      if (uncompressed > 100 * std::size_t(compressed) + 1024)
        throw fail("binary_compressed block of " + std::to_string(compressed) + " bytes cannot unpack to the " +
                   std::to_string(uncompressed) + " bytes the header needs");
      if (body - 8 < compressed)
        throw fail("truncated: binary_compressed block of " + std::to_string(compressed) + " bytes but the file holds " +
                   std::to_string(body - 8));
    }
  } else {
    checkNoHeaderAfterData(in, lineNo, fail);
    checkAsciiBody(in, h, lineNo, fail);
  }
  return h;
}

std::string formatPcdHeader(const PointTable& t, PcdEncoding encoding) {
  std::string s = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS";
  for (const PointField& f : t.fields) (s += ' ') += f.name;
  s += "\nSIZE";
  for (const PointField& f : t.fields) (s += ' ') += std::to_string(sizeOf(f.type));
  s += "\nTYPE";
  for (const PointField& f : t.fields) s += std::string(" ") + typeLetter(f.type);
  s += "\nCOUNT";
  for (const PointField& f : t.fields) (s += ' ') += std::to_string(f.count);
  s += "\nWIDTH " + std::to_string(t.width) + "\nHEIGHT " + std::to_string(t.height) + "\nVIEWPOINT";
  const Eigen::Vector3d p = t.viewpoint.translation();
  const Eigen::Quaterniond q(t.viewpoint.linear());
  for (double v : {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()}) {
    char buf[40];
    std::snprintf(buf, sizeof buf, " %.17g", v);
    s += buf;
  }
  s += "\nPOINTS " + std::to_string(t.size()) + "\nDATA ";
  s += encoding == PcdEncoding::Ascii ? "ascii" : encoding == PcdEncoding::Binary ? "binary" : "binary_compressed";
  s += "\n";
  return s;
}

}  // namespace ghostlab::io
