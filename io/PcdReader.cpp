#include "io/PcdReader.h"

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include "io/PcdHeader.h"
#include "io/PclTable.h"

namespace ghostlab::io {

PointTable readPcd(const std::filesystem::path& file) {
  const PcdHeader header = readPcdHeader(file);  // throws for what PCL would crash or lie on
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  pcl::PCLPointCloud2 cloud;
  Eigen::Vector4f origin;
  Eigen::Quaternionf orientation;
  int version = 0;
  pcl::PCDReader reader;
  if (reader.read(file.string(), cloud, origin, orientation, version, 0) != 0)
    throw std::runtime_error(file.string() + ": PCL could not read the point data (corrupt body?)");
  if (std::size_t(cloud.width) * cloud.height != header.points)
    throw std::runtime_error(file.string() + ": read " + std::to_string(std::size_t(cloud.width) * cloud.height) +
                             " points but the header says " + std::to_string(header.points));
  PointTable t = tableFromPcl(std::move(cloud), origin, orientation, file);
  t.viewpoint = header.viewpoint;  // full double precision from the text
  return t;
}

}  // namespace ghostlab::io
