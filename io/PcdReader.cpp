#include "io/PcdReader.h"

#include <fstream>

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include "io/PcdHeader.h"
#include "io/PclTable.h"

namespace ghostlab::io {

PointTable readPcd(const std::filesystem::path& file) {
  const PcdHeader header = readPcdHeader(file);  // throws for what PCL would crash or lie on
  if (header.encoding == PcdEncoding::Binary) {
    // A binary body is the records as they are: read here, not by PCL, which goes on reading
    // header lines after DATA, so a body whose first bytes spell a keyword ("COLUMNS ...")
    // redefined the fields from binary garbage (found by fuzzing: tests/fuzz/regressions/pcd).
    // readPcdHeader has checked that the file holds every record.
    PointTable t;
    t.width = header.width;
    t.height = header.height;
    t.pointStep = header.pointStep;
    t.fields = header.fields;
    t.data.resize(header.points * header.pointStep);
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(header.dataOffset));
    if (!in.read(reinterpret_cast<char*>(t.data.data()), std::streamsize(t.data.size())))
      throw std::runtime_error(file.string() + ": truncated: the points end before the header's " +
                               std::to_string(header.points) + " records");
    t.viewpoint = header.viewpoint;
    return t;
  }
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
