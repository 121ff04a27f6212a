#include "io/PlyReader.h"

#include <pcl/console/print.h>
#include <pcl/io/ply_io.h>

#include <fstream>

#include "io/PclTable.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

PointTable readPly(const fs::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!fs::exists(file, ec)) throw std::runtime_error(name + ": no such file");
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error(name + ": is not a regular file");
  {
    std::ifstream in(file, std::ios::binary);
    std::string magic;
    std::getline(in, magic);
    if (!magic.empty() && magic.back() == '\r') magic.pop_back();
    if (magic != "ply") throw std::runtime_error(name + ": is not a PLY file (no 'ply' magic line)");
  }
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
