#include "io/PlyReader.h"

#include <pcl/console/print.h>
#include <pcl/io/ply_io.h>

#include <fstream>
#include <set>
#include <sstream>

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
  std::string element;
  std::set<std::string> vertexProperties;
  int lineNo = 1;
  while (std::getline(in, line)) {
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "end_header") break;
    if (key == "element") {
      words >> element;
    } else if (key == "property" && element == "vertex") {
      std::string type, prop;
      words >> type;
      if (type == "list") words >> type >> type;
      words >> prop;
      if (!vertexProperties.insert(prop).second)
        throw std::runtime_error(name + ": line " + std::to_string(lineNo) + ": vertex property '" + prop + "' is listed twice");
    }
    if (lineNo > 100000) throw std::runtime_error(name + ": no end_header in the first 100000 lines");
  }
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
