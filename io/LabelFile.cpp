#include "io/LabelFile.h"

#include <fstream>
#include <stdexcept>
#include <string>

#include "io/AtomicFile.h"

namespace ghostlab::io {

namespace fs = std::filesystem;

std::vector<std::uint32_t> readLabelValues(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw std::runtime_error(file.string() + ": no such label file");
  const auto bytes = fs::file_size(file, ec);
  if (ec) throw std::runtime_error(file.string() + ": cannot read its size: " + ec.message());
  if (bytes % 4 != 0)
    throw std::runtime_error(file.string() + ": " + std::to_string(bytes) +
                             " bytes is not a whole number of uint32 labels");
  std::ifstream in(file, std::ios::binary);
  std::vector<unsigned char> raw(bytes);
  if (!in.read(reinterpret_cast<char*>(raw.data()), std::streamsize(bytes)))
    throw std::runtime_error(file.string() + ": read failed");
  std::vector<std::uint32_t> values(bytes / 4);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const unsigned char* b = raw.data() + 4 * i;
    values[i] = std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 |
                std::uint32_t(b[3]) << 24;
  }
  return values;
}

void writeLabelValues(const fs::path& file, const std::vector<std::uint32_t>& values) {
  std::string raw(values.size() * 4, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t v = values[i];
    raw[4 * i] = char(v & 0xFF);
    raw[4 * i + 1] = char((v >> 8) & 0xFF);
    raw[4 * i + 2] = char((v >> 16) & 0xFF);
    raw[4 * i + 3] = char((v >> 24) & 0xFF);
  }
  writeFileAtomically(file, raw);
}

LabelLayer readLabelFile(const fs::path& file, std::size_t expectedPoints) {
  const std::vector<std::uint32_t> values = readLabelValues(file);
  if (values.size() != expectedPoints)
    throw std::runtime_error(file.string() + ": " + std::to_string(values.size()) +
                             " labels for a session of " + std::to_string(expectedPoints) +
                             " points");
  LabelLayer layer;
  layer.codes.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t semantic = values[i] & 0xFFFFu;
    if (semantic > 255)
      throw std::runtime_error(file.string() + ": label " + std::to_string(semantic) + " of point " +
                               std::to_string(i) + " is no GhostLab label code (0..255)");
    layer.codes[i] = LabelCode(semantic);
  }
  return layer;
}

void writeLabelFile(const fs::path& file, const LabelLayer& labels) {
  std::vector<std::uint32_t> values(labels.codes.begin(), labels.codes.end());
  writeLabelValues(file, values);
}

}  // namespace ghostlab::io
