#include "io/LabelSidecar.h"

#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "io/AtomicFile.h"
#include "io/JsonReader.h"

namespace ghostlab::io {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {
constexpr const char* kFormat = "ghostlab-label-sidecar";
constexpr int kVersion = 1;
/// A review's cluster radius above this (m) is no radius for a room-sized team's points.
constexpr double kMaxClusterRadius = 100;
}  // namespace

fs::path sidecarOf(const fs::path& labelFile) { return fs::path(labelFile.string() + ".json"); }

std::string isoTime(std::int64_t unixSeconds) {
  const std::time_t t = std::time_t(unixSeconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return b;
}

bool parseIsoTime(const std::string& text, std::int64_t& unixSeconds) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0, s = 0;
  char z = 0;
  if (text.size() != 20 || std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%2d%c", &y, &mo, &d, &h, &mi, &s, &z) != 7 ||
      z != 'Z')
    return false;
  if (y < 1970 || y > 9999 || mo < 1 || mo > 12 || d < 1 || d > 31 || h > 23 || mi > 59 || s > 60) return false;
  std::tm tm{};
  tm.tm_year = y - 1900;
  tm.tm_mon = mo - 1;
  tm.tm_mday = d;
  tm.tm_hour = h;
  tm.tm_min = mi;
  tm.tm_sec = s;
  unixSeconds = std::int64_t(timegm(&tm));
  return true;
}

std::string formatLabelSidecar(const LabelSidecar& sc, const LabelClasses& classes) {
  const labels::LabelProvenance& p = sc.provenance;
  json j{{"format", kFormat}, {"version", kVersion}, {"annotator", p.annotator}, {"created", isoTime(p.created)},
         {"saved", isoTime(p.saved)}, {"labeling_seconds", p.labelingSeconds}, {"tool", p.tool}};
  if (sc.review) {
    const labels::ReviewState& r = *sc.review;
    json labelsJson = json::array();
    for (const auto& l : r.labels) {
      json ids = json::array();
      for (LabelCode c : l) ids.push_back(classes.idOf(c).value_or(0));
      labelsJson.push_back(std::move(ids));
    }
    j["review"] = {{"sources", r.sources}, {"points", r.points}, {"labels", std::move(labelsJson)},
                   {"settled", r.settled},  {"cluster", r.cluster}};
    // In micrometres' precision: 0.2, not the float's 0.20000000298...; it reads back as the same float.
    if (r.radius > 0) j["review"]["cluster_radius"] = std::round(double(r.radius) * 1e6) / 1e6;
  }
  return j.dump(1) + "\n";
}

LabelSidecar parseLabelSidecar(std::string_view text, const fs::path& file, const LabelClasses& classes) {
  const JsonReader r(file);
  const json j = r.parseText(text);
  if (r.string(j, "", "format") != kFormat) r.fail("format", std::string("must be \"") + kFormat + "\"");
  r.integer(j, "", "version", kVersion, kVersion);
  LabelSidecar sc;
  labels::LabelProvenance& p = sc.provenance;
  p.annotator = r.string(j, "", "annotator");
  if (!parseIsoTime(r.string(j, "", "created"), p.created)) r.fail("created", "must be a time like 2026-12-20T23:40:05Z");
  if (!parseIsoTime(r.string(j, "", "saved"), p.saved)) r.fail("saved", "must be a time like 2026-12-20T23:40:05Z");
  p.labelingSeconds = r.number(j, "", "labeling_seconds");
  if (!(p.labelingSeconds >= 0 && p.labelingSeconds < 1e9)) r.fail("labeling_seconds", "must be 0 or more seconds");
  if (r.has(j, "tool")) p.tool = r.string(j, "", "tool");
  if (r.has(j, "review")) {
    const json& rv = r.object(j, "", "review");
    labels::ReviewState st;
    const json& sources = r.array(rv, "review", "sources");
    for (std::size_t i = 0; i < sources.size(); ++i) {
      if (!sources[i].is_string()) r.fail(JsonReader::index("review.sources", i), "must be a string");
      st.sources.push_back(sources[i].get<std::string>());
    }
    auto whole = [&r](const json& v, const std::string& at, std::int64_t max) -> std::int64_t {
      if (!v.is_number_integer()) r.fail(at, "must be a whole number");
      const auto i = wholeNumberIn(v, 0, max);
      if (!i) r.fail(at, "is outside 0.." + std::to_string(max));
      return *i;
    };
    const json& points = r.array(rv, "review", "points");
    for (std::size_t i = 0; i < points.size(); ++i)
      st.points.push_back(std::uint32_t(whole(points[i], JsonReader::index("review.points", i), 0xFFFFFFFFll)));
    const json& labelsJson = r.array(rv, "review", "labels", sources.size());
    if (sources.empty() && !labelsJson.empty()) r.fail("review.labels", "has labels of no source");
    for (std::size_t s = 0; s < labelsJson.size(); ++s) {
      const std::string at = JsonReader::index("review.labels", s);
      if (!labelsJson[s].is_array() || labelsJson[s].size() != points.size())
        r.fail(at, "must be an array of " + std::to_string(points.size()) + " ids, one per point");
      std::vector<LabelCode> codes;
      for (std::size_t k = 0; k < labelsJson[s].size(); ++k)
        codes.push_back(classes.codeOf(std::uint32_t(whole(labelsJson[s][k], JsonReader::index(at, k), 0xFFFFFFFFll)))
                            .value_or(label::kUnknown));
      st.labels.push_back(std::move(codes));
    }
    const json& settled = r.array(rv, "review", "settled", points.size());
    for (std::size_t i = 0; i < settled.size(); ++i)
      st.settled.push_back(std::uint8_t(whole(settled[i], JsonReader::index("review.settled", i), 1)));
    st.cluster = std::uint32_t(r.integer(rv, "review", "cluster", 0, 0xFFFFFFFFll));
    if (r.has(rv, "cluster_radius")) {  // (absent in a merge's file before its review was opened)
      const double radius = r.number(rv, "review", "cluster_radius");
      if (!(radius > 0 && radius <= kMaxClusterRadius))
        r.fail("review.cluster_radius", "must be a radius above 0 and at most " + std::to_string(int(kMaxClusterRadius)) + " m");
      st.radius = float(radius);
    }
    if (!st.consistent()) r.fail("review.points", "must be ascending, each point once");
    sc.review = std::move(st);
  }
  return sc;
}

void writeLabelSidecar(const fs::path& labelFile, const LabelSidecar& sidecar, const LabelClasses& classes) {
  writeFileAtomically(sidecarOf(labelFile), formatLabelSidecar(sidecar, classes));
}

std::optional<LabelSidecar> readLabelSidecar(const fs::path& labelFile, const LabelClasses& classes) {
  const fs::path file = sidecarOf(labelFile);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return parseLabelSidecar(text, file, classes);
}

}  // namespace ghostlab::io
