#include "io/PlyReader.h"

#include <pcl/console/print.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include "io/PclTable.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

namespace {

/// Checks the header for what PCL's PLY reader does not survive: it aborts the process (an
/// assert in its property callbacks) on a vertex with some colour channels and not others,
/// or a property named twice (found by fuzzing: tests/fuzz/regressions/ply).
void checkPlyHeader(const fs::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  std::string line;
  std::getline(in, line);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "ply") throw std::runtime_error(name + ": is not a PLY file (no 'ply' magic line)");
  std::string element, format;
  std::set<std::string> vertexProperties;
  // Each element's count and the fewest bytes one item takes (PCL allocates count x size
  // before reading: a 100 GB claim was found by fuzzing, tests/fuzz/regressions/ply).
  struct Element {
    std::string name;
    std::uint64_t count = 0, bytes = 0;
  };
  std::vector<Element> elements;
  auto typeSize = [](const std::string& t) -> std::uint64_t {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "double" || t == "float64") return 8;
    return 4;
  };
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header") break;
    // PCL's parser finds the keyword after leading white space but hands the whole line to
    // its obj_info callback, which asserts (aborting the process) that the line begins with
    // it (a fuzz finding: "\fobj_info ...").
    if (key == "obj_info" && line.compare(0, 8, "obj_info") != 0)
      throw std::runtime_error(name + ": line " + std::to_string(lineNo) + ": white space before 'obj_info'");
    if (key == "format") {
      words >> format;
    } else if (key == "element") {
      std::string count;
      words >> element >> count;
      if (count.empty() || count.find_first_not_of("0123456789") != std::string::npos || count.size() > 18)
        throw std::runtime_error(name + ": line " + std::to_string(lineNo) + ": element '" + element + "' has count '" +
                                 count + "', not a whole number");
      elements.push_back({element, std::stoull(count), 0});
    } else if (key == "property" && !elements.empty()) {
      std::string type, prop;
      words >> type;
      const bool list = type == "list";
      // PCL sizes a vertex list from the first vertex's and asserts (aborting the process) on
      // a later, longer one (a fuzz finding); a point cloud's vertex properties are scalars.
      if (list && element == "vertex")
        throw std::runtime_error(name + ": line " + std::to_string(lineNo) +
                                 ": the vertex has a list property (a point cloud's vertex properties are single values)");
      if (list) words >> type;  // the count's type: a list takes at least its count
      elements.back().bytes += format == "ascii" ? 2 : typeSize(type);
      if (list) words >> type;
      words >> prop;
      if (element == "vertex" && !vertexProperties.insert(prop).second)
        throw std::runtime_error(name + ": line " + std::to_string(lineNo) + ": vertex property '" + prop + "' is listed twice");
    }
    if (lineNo > 100000) throw std::runtime_error(name + ": no end_header in the first 100000 lines");
  }
  const std::streamoff headerEnd = in.tellg();
  std::error_code ec;
  const std::uint64_t size = fs::file_size(file, ec);
  const std::uint64_t body = !ec && headerEnd > 0 && std::uint64_t(headerEnd) <= size ? size - std::uint64_t(headerEnd) : 0;
  // An item takes at least a byte: an ascii item is at least its line's end, and an element
  // with no properties, whose binary items take none, would have PCL's parser loop over a
  // claimed count of 10^17 doing nothing (a hang found by fuzzing, tests/fuzz/regressions/ply).
  for (const Element& e : elements)
    if (e.count > body / std::max<std::uint64_t>(e.bytes, 1))
      throw std::runtime_error(name + ": element '" + e.name + "' claims " + std::to_string(e.count) + " items, more than the " +
                               std::to_string(body) + " bytes after the header can hold");
  for (const char* prefix : {"", "diffuse_"}) {
    const std::string r = std::string(prefix) + "red", g = std::string(prefix) + "green", b = std::string(prefix) + "blue";
    const int present = int(vertexProperties.count(r) + vertexProperties.count(g) + vertexProperties.count(b));
    if (present != 0 && present != 3)
      throw std::runtime_error(name + ": the vertex has some of '" + r + "', '" + g + "', '" + b +
                               "' but not all three (a colour needs each channel)");
  }
}

}  // namespace

PointTable readPly(const fs::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw std::runtime_error(name + ": no such file");
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error(name + ": is not a regular file");
  checkPlyHeader(file);
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  int version = 0;
  pcl::PLYReader reader;
  if (reader.read(name, cloud, origin, orientation, version, 0) != 0)
    throw std::runtime_error(name + ": malformed or truncated PLY (PCL could not parse it)");
  return tableFromPcl(std::move(cloud), origin, orientation, file);
}

}  // namespace ghostlab::io
