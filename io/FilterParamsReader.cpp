#include "io/FilterParamsReader.h"

#include <set>
#include <stdexcept>

#include "core/filters/BodyFilter.h"
#include "core/filters/DirectionFilter.h"
#include "core/filters/FilterPipeline.h"
#include "core/filters/FilterRegistry.h"
#include "core/filters/FrequencyFilter.h"
#include "core/filters/OccupancyFilter.h"
#include "core/filters/PositionFilter.h"
#include "core/filters/VfaFilter.h"
#include "core/filters/VisibilityFilter.h"
#include "io/AssetPaths.h"
#include "io/JsonReader.h"

namespace ghostlab::io {

namespace {

using json = nlohmann::json;

enum class Bound { Open, Closed, None };

class Parser {
 public:
  explicit Parser(const std::string& source) : r_(source) {}

  std::unique_ptr<Filter> filter(const json& obj, const std::string& path) {
    if (!obj.is_object()) r_.fail(path.empty() ? "(top level)" : path, "must be an object (found " + std::string(obj.type_name()) + ")");
    const std::string name = r_.string(obj, path, "filter");
    std::unique_ptr<Filter> f;
    try {
      f = makeFilter(name);
    } catch (const std::invalid_argument& e) {
      r_.fail(JsonReader::join(path, "filter"), std::string("names an ") + e.what());
    }
    std::set<std::string> keys{"filter"};
    if (auto* p = dynamic_cast<FrequencyFilter*>(f.get())) {
      num(obj, path, "resolution", p->params.resolution, 0, Bound::Open, 100, keys);
      num(obj, path, "k", p->params.k, 0, Bound::Closed, 1e6, keys);
    } else if (auto* p = dynamic_cast<VisibilityFilter*>(f.get())) {
      num(obj, path, "resolution", p->params.resolution, 0, Bound::Open, 100, keys);
      num(obj, path, "gap", p->params.gap, 0, Bound::Closed, 1e3, keys);
      num(obj, path, "depth", p->params.depth, 0, Bound::Closed, 1e3, keys);
      integer(obj, path, "min_count", p->params.minCount, 1, 1 << 30, keys);
    } else if (auto* p = dynamic_cast<PositionFilter*>(f.get())) {
      num(obj, path, "k", p->params.k, 0, Bound::Open, 1e3, keys);
      num(obj, path, "sigma", p->params.sigma, 0, Bound::Closed, 1e3, keys);
    } else if (auto* p = dynamic_cast<DirectionFilter*>(f.get())) {
      num(obj, path, "half_angle_deg", p->params.halfAngleDeg, 0, Bound::Open, 90, keys, true);
      num(obj, path, "beyond", p->params.beyond, -1e6, Bound::None, 1e6, keys);
    } else if (auto* p = dynamic_cast<BodyFilter*>(f.get())) {
      num(obj, path, "k", p->params.k, 0, Bound::Closed, 1e3, keys);
      num(obj, path, "margin", p->params.margin, 0, Bound::Closed, 10, keys);
      num(obj, path, "floor_gap", p->params.floorGap, 0, Bound::Closed, 10, keys);
      integer(obj, path, "beacons", p->params.beacons, 0, 1, keys);
    } else if (auto* p = dynamic_cast<OccupancyFilter*>(f.get())) {
      num(obj, path, "resolution", p->params.resolution, 0, Bound::Open, 100, keys);
      num(obj, path, "hit", p->params.hit, 0, Bound::Closed, 1e3, keys);
      num(obj, path, "miss", p->params.miss, -1e3, Bound::None, 0, keys);
      num(obj, path, "threshold", p->params.threshold, -1e6, Bound::None, 1e6, keys);
      num(obj, path, "clearance", p->params.clearance, 0, Bound::Closed, 10, keys);
      integer(obj, path, "min_frames", p->params.minFrames, 1, 1000000, keys);
      num(obj, path, "pose_sigmas", p->params.poseSigmas, 0, Bound::Closed, 100, keys);
      num(obj, path, "max_stop", p->params.maxStop, 0, Bound::Closed, 100, keys);
      integer(obj, path, "auto_calibrate", p->params.autoCalibrate, 0, 1, keys);
      integer(obj, path, "hits_per_robot", p->params.hitsPerRobot, 0, 1, keys);
      num(obj, path, "unknown_pose_xy", p->params.unknownPoseXY, 0, Bound::Closed, 10, keys);
      num(obj, path, "unknown_pose_theta_deg", p->params.unknownPoseThetaDeg, 0, Bound::Closed, 90, keys);
    } else if (auto* p = dynamic_cast<VfaFilter*>(f.get())) {
      vfa(obj, path, p->params, keys);
    } else if (auto* p = dynamic_cast<FilterPipeline*>(f.get())) {
      pipeline(obj, path, *p, keys);
    }
    for (const auto& [k, v] : obj.items())
      if (!keys.count(k)) {
        std::string known;
        for (const auto& s : keys) known += (known.empty() ? "" : ", ") + s;
        r_.fail(JsonReader::join(path, k), "is not a parameter of filter '" + name + "' (known: " + known + ")");
      }
    return f;
  }

 private:
  void num(const json& obj, const std::string& path, const char* key, float& dst, double lo, Bound loB, double hi,
           std::set<std::string>& keys, bool hiOpen = false) {
    keys.insert(key);
    if (!r_.has(obj, key)) return;
    const double v = r_.number(obj, path, key);
    const bool okLo = loB == Bound::None || (loB == Bound::Open ? v > lo : v >= lo);
    const bool okHi = hiOpen ? v < hi : v <= hi;
    if (!okLo || !okHi) {
      const std::string range = std::string(loB == Bound::Open ? "(" : "[") + (loB == Bound::None ? "-inf" : fmt(lo)) + ", " +
                                fmt(hi) + (hiOpen ? ")" : "]");
      r_.fail(JsonReader::join(path, key), "is " + fmt(v) + ", outside " + range);
    }
    dst = float(v);
  }
  void integer(const json& obj, const std::string& path, const char* key, int& dst, int lo, int hi,
               std::set<std::string>& keys) {
    keys.insert(key);
    if (r_.has(obj, key)) dst = int(r_.integer(obj, path, key, lo, hi));
  }
  static std::string fmt(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }

  void vfa(const json& obj, const std::string& path, VfaParams& p, std::set<std::string>& keys) {
    keys.insert({"spotlights", "spotlight_construction", "colour_blocks", "colour_fit"});
    if (r_.has(obj, "spotlights")) {
      const json& s = obj["spotlights"];
      const std::string sp = JsonReader::join(path, "spotlights");
      if (s.is_string() && s.get<std::string>() == "auto") {
        p.autoSpotlights = true;
      } else if (s.is_array()) {
        p.autoSpotlights = false;
        p.spotlights.clear();
        for (std::size_t i = 0; i < s.size(); ++i) {
          const std::string bp = JsonReader::index(sp, i);
          const auto mn = r_.numbers(s[i], bp, "min", 3), mx = r_.numbers(s[i], bp, "max", 3);
          for (int a = 0; a < 3; ++a)
            if (mn[std::size_t(a)] > mx[std::size_t(a)]) r_.fail(bp, "has min greater than max on axis " + std::string(1, "xyz"[a]));
          for (const auto& [k, v] : s[i].items())
            if (k != "min" && k != "max") r_.fail(JsonReader::join(bp, k), "is not a box key (known: min, max)");
          p.spotlights.emplace_back(Eigen::Vector3f(float(mn[0]), float(mn[1]), float(mn[2])),
                                    Eigen::Vector3f(float(mx[0]), float(mx[1]), float(mx[2])));
        }
      } else {
        r_.fail(sp, "must be \"auto\" or an array of boxes");
      }
    }
    if (r_.has(obj, "spotlight_construction")) {
      const std::string cp = JsonReader::join(path, "spotlight_construction");
      const json& c = r_.object(obj, path, "spotlight_construction");
      std::set<std::string> ck;
      integer(c, cp, "slices", p.spotlight.slices, 1, 360, ck);
      num(c, cp, "slice_angle_deg", p.spotlight.sliceAngleDeg, 0, Bound::Open, 180, ck);
      num(c, cp, "thickness", p.spotlight.thickness, 0, Bound::Open, 100, ck);
      num(c, cp, "distant_fraction", p.spotlight.distantFraction, 0, Bound::Open, 1, ck);
      num(c, cp, "padding", p.spotlight.padding, 0, Bound::Closed, 10, ck);
      integer(c, cp, "poses_per_robot", p.spotlight.posesPerRobot, 1, 100000, ck);
      integer(c, cp, "max_samples", p.spotlight.maxSamples, 100, 1 << 30, ck);
      unknownKeys(c, cp, ck);
    }
    if (r_.has(obj, "colour_blocks")) {
      const json& s = obj["colour_blocks"];
      const std::string sp = JsonReader::join(path, "colour_blocks");
      if (s.is_string() && s.get<std::string>() == "auto") {
        p.autoColourBlocks = true;
      } else if (s.is_array()) {
        p.autoColourBlocks = false;
        p.colourBlocks.clear();
        for (std::size_t i = 0; i < s.size(); ++i) {
          const std::string bp = JsonReader::index(sp, i);
          ColourBlock b;
          auto rgb = [&](const char* key, Rgb8& out) {
            const auto v = r_.numbers(s[i], bp, key, 3);
            std::uint8_t c[3];
            for (int a = 0; a < 3; ++a) {
              if (!(v[std::size_t(a)] >= 0 && v[std::size_t(a)] <= 255))
                r_.fail(JsonReader::join(bp, key), "must hold values in 0..255");
              c[a] = std::uint8_t(v[std::size_t(a)]);
            }
            out = {c[0], c[1], c[2]};
          };
          rgb("min", b.min);
          rgb("max", b.max);
          for (const auto& [k, v] : s[i].items())
            if (k != "min" && k != "max") r_.fail(JsonReader::join(bp, k), "is not a colour-block key (known: min, max)");
          p.colourBlocks.push_back(b);
        }
      } else {
        r_.fail(sp, "must be \"auto\" or an array of colour blocks");
      }
    }
    if (r_.has(obj, "colour_fit")) {
      const std::string cp = JsonReader::join(path, "colour_fit");
      const json& c = r_.object(obj, path, "colour_fit");
      std::set<std::string> ck;
      num(c, cp, "k", p.colour.k, 0, Bound::Closed, 100, ck);
      num(c, cp, "min_half_width", p.colour.minHalfWidth, 0, Bound::Closed, 255, ck);
      unknownKeys(c, cp, ck);
    }
  }

  void pipeline(const json& obj, const std::string& path, FilterPipeline& p, std::set<std::string>& keys) {
    keys.insert({"name", "mode", "stages"});
    if (r_.has(obj, "name")) p.setName(r_.string(obj, path, "name"));
    if (r_.has(obj, "mode")) {
      const std::string m = r_.string(obj, path, "mode");
      if (!parsePipelineMode(m, p.mode))
        r_.fail(JsonReader::join(path, "mode"), "is '" + m + "', not one of union, intersection, sequence");
    }
    if (r_.has(obj, "stages")) {
      const json& st = r_.array(obj, path, "stages");
      p.stages.clear();
      for (std::size_t i = 0; i < st.size(); ++i) p.add(filter(st[i], JsonReader::index(JsonReader::join(path, "stages"), i)));
    }
    if (p.stages.empty()) r_.fail(JsonReader::join(path, "stages"), "is missing or empty: a pipeline needs at least one stage");
  }

  void unknownKeys(const json& obj, const std::string& path, const std::set<std::string>& keys) {
    for (const auto& [k, v] : obj.items())
      if (!keys.count(k)) r_.fail(JsonReader::join(path, k), "is not a known key");
  }

  JsonReader r_;
};

}  // namespace

std::unique_ptr<Filter> parseFilterParams(const json& doc, const std::string& source) {
  return Parser(source).filter(doc, "");
}

std::unique_ptr<Filter> readFilterParams(const std::filesystem::path& file) {
  const json doc = JsonReader(file).parseFile();
  return parseFilterParams(doc, file.string());
}

std::unique_ptr<Filter> filterFromSpec(const std::string& spec) {
  const bool isFile = spec.size() > 5 && spec.substr(spec.size() - 5) == ".json";
  if (isFile) return readFilterParams(spec);
  const auto names = filterNames();
  if (std::find(names.begin(), names.end(), spec) != names.end()) return makeFilter(spec);
  std::error_code ec;
  const auto preset = assetsDir() / "presets" / (spec + ".json");
  if (std::filesystem::is_regular_file(preset, ec)) return readFilterParams(preset);
  return makeFilter(spec);  // throws, listing the known names
}

}  // namespace ghostlab::io
