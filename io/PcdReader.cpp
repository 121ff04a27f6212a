#include "io/PcdReader.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <vector>

#include <pcl/console/print.h>
#include <pcl/io/lzf.h>
#include <pcl/io/pcd_io.h>

#include "io/PcdHeader.h"
#include "io/PclTable.h"

namespace ghostlab::io {

namespace {

/// The empty table the header describes (its records zeroed), for a body read here.
PointTable tableOf(const PcdHeader& header) {
  PointTable t;
  t.width = header.width;
  t.height = header.height;
  t.pointStep = header.pointStep;
  t.fields = header.fields;
  t.viewpoint = header.viewpoint;
  t.data.resize(header.points * header.pointStep);
  return t;
}

}  // namespace

PointTable readPcd(const std::filesystem::path& file) {
  const PcdHeader header = readPcdHeader(file);  // throws for what PCL would crash or lie on
  if (header.encoding == PcdEncoding::Binary) {
    // A binary body is the records as they are: read here, not by PCL, which goes on reading
    // header lines after DATA, so a body whose first bytes spell a keyword ("COLUMNS ...")
    // redefined the fields from binary garbage (found by fuzzing: tests/fuzz/regressions/pcd).
    // readPcdHeader has checked that the file holds every record.
    PointTable t = tableOf(header);
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(header.dataOffset));
    if (!in.read(reinterpret_cast<char*>(t.data.data()), std::streamsize(t.data.size())))
      throw std::runtime_error(file.string() + ": truncated: the points end before the header's " +
                               std::to_string(header.points) + " records");
    return t;
  }
  if (header.encoding == PcdEncoding::BinaryCompressed) {
    // Read here too, for the same reason (a damaged header with a second DATA line made PCL
    // allocate 805 MB: tests/fuzz/regressions/label_pcd). The block is PCL's: two u32 sizes,
    // then LZF of the fields one after another (all x, then all y, ...), each field's values
    // for every point. readPcdHeader has checked both sizes against the file and the header.
    PointTable t = tableOf(header);
    if (header.points == 0) return t;
    std::ifstream in(file, std::ios::binary);
    in.seekg(std::streamoff(header.dataOffset));
    std::uint32_t sizes[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes), 8);
    std::vector<std::uint8_t> packed(sizes[0]), fieldMajor(sizes[1]);
    if (!in.read(reinterpret_cast<char*>(packed.data()), std::streamsize(packed.size())))
      throw std::runtime_error(file.string() + ": truncated: the binary_compressed block ends early");
    if (pcl::lzfDecompress(packed.data(), sizes[0], fieldMajor.data(), sizes[1]) != sizes[1])
      throw std::runtime_error(file.string() + ": the binary_compressed block is damaged (it does not unpack to " +
                               std::to_string(sizes[1]) + " bytes)");
    std::size_t from = 0;
    for (const PointField& f : t.fields) {
      const std::size_t bytes = sizeOf(f.type) * f.count;
      for (std::size_t i = 0; i < header.points; ++i)
        std::memcpy(t.data.data() + i * t.pointStep + f.offset, fieldMajor.data() + from + i * bytes, bytes);
      from += header.points * bytes;
    }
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
