#pragma once
// Typed access to the members of a parsed JSON document (a manifest) that names the file
// and the key path in every error: "<file>: key 'frames[3].stamp' is missing".
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace ghostlab::io {

/// The whole number `v` holds, when it is one in [lo, hi]; nothing for a float (-3.2), a value
/// outside (2^40 for an int, 2^64 - 1 for an int64) or not a number. The JSON readers' integer
/// fields go through it (a session manifest's colours, read as whole doubles, are the exception):
/// nlohmann's get<int> converts such values unchecked, undefined behaviour for a float and a
/// silent wrap for a wider integer (fuzz findings: tests/fuzz/regressions/input_recording,
/// foxglove_frame).
std::optional<std::int64_t> wholeNumberIn(const nlohmann::json& v, std::int64_t lo, std::int64_t hi);

/// Whether nlohmann's get<T>() of `v` keeps every number it converts: for an integer T, each is
/// a whole number T holds (as wholeNumberIn); for float, each is within a float's range (1e300 is
/// not); for a std::vector, each element fits. A value of the wrong type passes, because get<T>
/// throws its own type error for it.
template <class T>
bool numbersFit(const nlohmann::json& v) {
  if constexpr (requires { typename T::value_type; typename T::allocator_type; } && !std::is_same_v<T, std::string> &&
                !std::is_same_v<T, nlohmann::json>) {
    if (v.is_array())
      for (const nlohmann::json& e : v)
        if (!numbersFit<typename T::value_type>(e)) return false;
    return true;
  } else if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    static_assert(std::is_signed_v<T> || sizeof(T) < sizeof(std::int64_t), "T's range must fit in int64");
    return !v.is_number() || wholeNumberIn(v, std::numeric_limits<T>::min(), std::numeric_limits<T>::max()).has_value();
  } else if constexpr (std::is_same_v<T, float>) {
    return !v.is_number() || std::abs(v.get<double>()) <= double(std::numeric_limits<float>::max());
  } else {
    return true;
  }
}

class JsonReader {
 public:
  using json = nlohmann::json;
  explicit JsonReader(std::filesystem::path file) : file_(std::move(file)) {}

  /// Parses the file; throws "<file>: not valid JSON: ..." or "<file>: no such file".
  json parseFile() const;
  /// Parses `text` (the file's contents, read by the caller); throws "<file>: not valid JSON: ...".
  json parseText(std::string_view text) const;

  [[noreturn]] void fail(const std::string& keyPath, const std::string& problem) const;
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  static std::string index(const std::string& path, std::size_t i) { return path + "[" + std::to_string(i) + "]"; }

  bool has(const json& obj, const char* key) const { return obj.is_object() && obj.contains(key) && !obj[key].is_null(); }
  const json& member(const json& obj, const std::string& path, const char* key) const;
  const json& object(const json& obj, const std::string& path, const char* key) const;
  /// An array member; `size` > 0 requires exactly that many elements.
  const json& array(const json& obj, const std::string& path, const char* key, std::size_t size = 0) const;
  double number(const json& obj, const std::string& path, const char* key) const;
  std::int64_t integer(const json& obj, const std::string& path, const char* key, std::int64_t min,
                       std::int64_t max) const;
  std::string string(const json& obj, const std::string& path, const char* key) const;
  /// An array of exactly `size` numbers.
  std::vector<double> numbers(const json& obj, const std::string& path, const char* key, std::size_t size) const;

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace ghostlab::io
