#include "io/PcdWriter.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "io/PcdHeader.h"

namespace ghostlab::io {

namespace {
void checkTable(const std::filesystem::path& file, const PointTable& t) {
  if (t.data.size() != t.size() * t.pointStep)
    throw std::invalid_argument(file.string() + ": point table holds " + std::to_string(t.data.size()) +
                                " bytes for " + std::to_string(t.size()) + " records of " + std::to_string(t.pointStep));
}
}  // namespace

void writeBinaryPcd(const std::filesystem::path& file, const PointTable& t) {
  checkTable(file, t);
  const std::string header = formatPcdHeader(t, PcdEncoding::Binary);
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(file.string() + ": cannot open for writing");
  out.write(header.data(), std::streamsize(header.size()));
  out.write(reinterpret_cast<const char*>(t.data.data()), std::streamsize(t.data.size()));
  out.close();
  if (!out) throw std::runtime_error(file.string() + ": write failed: " + std::strerror(errno));
}

void writeBinaryPcdAtomically(const std::filesystem::path& file, const PointTable& t) {
  checkTable(file, t);
  AtomicFile out(file);
  out.write(formatPcdHeader(t, PcdEncoding::Binary));
  out.write(t.data.data(), t.data.size());
  out.commit();
}

}  // namespace ghostlab::io
