#include "io/JsonReader.h"

#include <fstream>
#include <stdexcept>

namespace ghostlab::io {

namespace {
std::string typeName(const nlohmann::json& v) { return v.type_name(); }
}  // namespace

namespace {
/// "[json.exception.parse_error.101] parse error at line 3, column 5: ..." -> after "] ".
[[noreturn]] void failParse(const std::filesystem::path& file, const nlohmann::json::parse_error& e) {
  std::string what = e.what();
  const auto p = what.find("] ");
  if (p != std::string::npos) what = what.substr(p + 2);
  throw std::runtime_error(file.string() + ": not valid JSON: " + what);
}
}  // namespace

std::optional<std::int64_t> wholeNumberIn(const nlohmann::json& v, std::int64_t lo, std::int64_t hi) {
  if (v.is_number_unsigned()) {  // (a non-negative integer: nlohmann keeps it as uint64)
    const std::uint64_t u = v.get<std::uint64_t>();
    if (hi < 0 || u > std::uint64_t(hi) || (lo > 0 && u < std::uint64_t(lo))) return std::nullopt;
    return std::int64_t(u);
  }
  if (!v.is_number_integer()) return std::nullopt;
  const std::int64_t i = v.get<std::int64_t>();
  if (i < lo || i > hi) return std::nullopt;
  return i;
}

JsonReader::json JsonReader::parseFile() const {
  std::ifstream in(file_);
  if (!in) throw std::runtime_error(file_.string() + ": no such file or not readable");
  try {
    return json::parse(in);
  } catch (const json::parse_error& e) {
    failParse(file_, e);
  }
}

JsonReader::json JsonReader::parseText(std::string_view text) const {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    failParse(file_, e);
  }
}

void JsonReader::fail(const std::string& keyPath, const std::string& problem) const {
  throw std::runtime_error(file_.string() + ": key '" + keyPath + "' " + problem);
}

const JsonReader::json& JsonReader::member(const json& obj, const std::string& path, const char* key) const {
  if (!obj.is_object()) fail(path.empty() ? "(top level)" : path, "must be an object (found " + typeName(obj) + ")");
  auto it = obj.find(key);
  if (it == obj.end()) fail(join(path, key), "is missing");
  return *it;
}

const JsonReader::json& JsonReader::object(const json& obj, const std::string& path, const char* key) const {
  const json& v = member(obj, path, key);
  if (!v.is_object()) fail(join(path, key), "must be an object (found " + typeName(v) + ")");
  return v;
}

const JsonReader::json& JsonReader::array(const json& obj, const std::string& path, const char* key,
                                          std::size_t size) const {
  const json& v = member(obj, path, key);
  if (!v.is_array()) fail(join(path, key), "must be an array (found " + typeName(v) + ")");
  if (size > 0 && v.size() != size)
    fail(join(path, key), "must have " + std::to_string(size) + " elements (found " + std::to_string(v.size()) + ")");
  return v;
}

double JsonReader::number(const json& obj, const std::string& path, const char* key) const {
  const json& v = member(obj, path, key);
  if (!v.is_number()) fail(join(path, key), "must be a number (found " + typeName(v) + ")");
  return v.get<double>();
}

std::int64_t JsonReader::integer(const json& obj, const std::string& path, const char* key, std::int64_t min,
                                 std::int64_t max) const {
  const json& v = member(obj, path, key);
  if (!v.is_number_integer()) fail(join(path, key), "must be a whole number (found " + typeName(v) + ")");
  const auto i = wholeNumberIn(v, min, max);
  if (!i) fail(join(path, key), "is " + v.dump() + ", outside " + std::to_string(min) + ".." + std::to_string(max));
  return *i;
}

std::string JsonReader::string(const json& obj, const std::string& path, const char* key) const {
  const json& v = member(obj, path, key);
  if (!v.is_string()) fail(join(path, key), "must be a string (found " + typeName(v) + ")");
  return v.get<std::string>();
}

std::vector<double> JsonReader::numbers(const json& obj, const std::string& path, const char* key,
                                        std::size_t size) const {
  const json& a = array(obj, path, key, size);
  std::vector<double> out;
  out.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number()) fail(index(join(path, key), i), "must be a number (found " + typeName(a[i]) + ")");
    out.push_back(a[i].get<double>());
  }
  return out;
}

}  // namespace ghostlab::io
