#include "io/LabelFile.h"

#include <fstream>
#include <map>
#include <optional>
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

LabelLayer labelLayerOf(const std::vector<std::uint32_t>& values, const LabelClasses& classes) {
  LabelLayer layer;
  layer.codes.resize(values.size());
  // Files hold few ids: remember the last one's class rather than look every value up.
  std::uint32_t lastId = 0;
  std::optional<LabelCode> lastCode = classes.codeOf(0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t id = values[i] & LabelClasses::kMaxId;
    if (id != lastId) {
      lastId = id;
      lastCode = classes.codeOf(id);
    }
    if (lastCode) {
      layer.codes[i] = *lastCode;
    } else {
      layer.codes[i] = label::kUnknown;
      layer.foreign.push_back({std::uint32_t(i), values[i]});
    }
  }
  return layer;
}

std::vector<std::uint32_t> labelValuesOf(const LabelLayer& labels, const LabelClasses& classes) {
  std::uint32_t ids[256];
  bool known[256];
  for (int c = 0; c < 256; ++c) {
    const auto id = classes.idOf(LabelCode(c));
    known[c] = id.has_value();
    ids[c] = id.value_or(0);
  }
  std::vector<std::uint32_t> values(labels.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const LabelCode c = labels.codes[i];
    if (!known[c])
      throw std::invalid_argument("point " + std::to_string(i) + " has label code " + std::to_string(int(c)) +
                                  ", which is no class of the class file");
    values[i] = ids[c];
  }
  for (const ForeignLabel& f : labels.foreign)
    if (f.point < values.size() && labels.codes[f.point] == label::kUnknown) values[f.point] = f.value;
  return values;
}

std::string foreignLabelNote(const fs::path& file, const LabelLayer& labels) {
  if (labels.foreign.empty()) return {};
  std::map<std::uint32_t, std::size_t> counts;
  for (const ForeignLabel& f : labels.foreign) ++counts[f.value & LabelClasses::kMaxId];
  std::string ids;
  std::size_t listed = 0;
  for (const auto& idCount : counts) {
    if (listed == 5) {
      ids += ", and " + std::to_string(counts.size() - listed) + " more";
      break;
    }
    ids += (listed ? ", " : "") + std::to_string(idCount.first) + " (" + std::to_string(idCount.second) +
           (idCount.second == 1 ? " point)" : " points)");
    ++listed;
  }
  return file.string() + ": class id " + ids + (counts.size() == 1 ? " is" : " are") +
         " in no class of the class file: shown as unknown, written back unchanged";
}

LabelLayer readLabelFile(const fs::path& file, std::size_t expectedPoints, const LabelClasses& classes) {
  const std::vector<std::uint32_t> values = readLabelValues(file);
  if (values.size() != expectedPoints)
    throw std::runtime_error(file.string() + ": " + std::to_string(values.size()) +
                             " labels for a session of " + std::to_string(expectedPoints) +
                             " points");
  return labelLayerOf(values, classes);
}

void writeLabelFile(const fs::path& file, const LabelLayer& labels, const LabelClasses& classes) {
  writeLabelValues(file, labelValuesOf(labels, classes));
}

}  // namespace ghostlab::io
