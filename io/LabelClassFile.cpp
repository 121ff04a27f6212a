#include "io/LabelClassFile.h"
#include "io/JsonReader.h"

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace ghostlab::io {

namespace {
using json = nlohmann::json;

std::string typeName(const json& v) { return v.type_name(); }

ClassRole roleOf(const std::string& role, const std::string& who) {
  if (role == "unknown") return ClassRole::Unknown;
  if (role == "static") return ClassRole::Static;
  if (role == "ghost") return ClassRole::Ghost;
  if (role == "other") return ClassRole::Other;
  throw std::invalid_argument(who + ": role \"" + role + "\" is none of unknown, static, ghost, other");
}

Rgb8 colourOf(const json& v, const std::string& who) {
  if (!v.is_array() || v.size() != 3)
    throw std::invalid_argument(who + ": colour must be [r, g, b] (found " + v.dump() + ")");
  std::uint8_t c[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const auto value = wholeNumberIn(v[i], 0, 255);
    if (!value) throw std::invalid_argument(who + ": colour must be [r, g, b] of 0..255 (found " + v.dump() + ")");
    c[i] = std::uint8_t(*value);
  }
  return {c[0], c[1], c[2]};
}

LabelClassDef classOf(const json& e, std::size_t index) {
  const std::string at = "class " + std::to_string(index + 1);
  if (!e.is_object()) throw std::invalid_argument(at + " must be an object (found " + typeName(e) + ")");
  if (!e.contains("name") || !e["name"].is_string()) throw std::invalid_argument(at + " has no \"name\" string");
  LabelClassDef c;
  c.name = e["name"].get<std::string>();
  const std::string who = "class \"" + c.name + "\"";
  if (e.contains("role")) {
    if (!e["role"].is_string()) throw std::invalid_argument(who + ": role must be a string");
    c.role = roleOf(e["role"].get<std::string>(), who);
  }
  if (!e.contains("id")) throw std::invalid_argument(who + " has no id");
  const json& id = e["id"];
  const auto idValue = wholeNumberIn(id, 0, std::int64_t(LabelClasses::kMaxId));
  if (!idValue)
    throw std::invalid_argument(who + ": id must be a whole number 0.." + std::to_string(LabelClasses::kMaxId) +
                                " (found " + id.dump() + ")");
  c.id = std::uint32_t(*idValue);
  if (e.contains("colour") && !e["colour"].is_null()) {
    if (e["colour"] == "robot") {
      if (c.role != ClassRole::Ghost) throw std::invalid_argument(who + ": only the ghost class takes its robot's colour");
    } else {
      c.colour = colourOf(e["colour"], who);
    }
  }
  if (e.contains("key") && !e["key"].is_null()) {
    if (!e["key"].is_string()) throw std::invalid_argument(who + ": key must be a string");
    c.key = e["key"].get<std::string>();
  }
  return c;
}
}  // namespace

LabelClasses parseLabelClasses(std::string_view text, const std::filesystem::path& file) {
  const json doc = JsonReader(file).parseText(text);
  try {
    if (!doc.is_object() || !doc.contains("classes") || !doc["classes"].is_array())
      throw std::invalid_argument("no \"classes\" array");
    std::vector<LabelClassDef> classes;
    const json& list = doc["classes"];
    for (std::size_t i = 0; i < list.size(); ++i) classes.push_back(classOf(list[i], i));
    return LabelClasses::from(std::move(classes));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

LabelClasses readLabelClasses(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": no such class file or not readable");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parseLabelClasses(text, file);
}

}  // namespace ghostlab::io
