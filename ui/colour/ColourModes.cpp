#include "ui/colour/ColourModes.h"

#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace ghostlab::ui {
namespace {

constexpr std::size_t kGrain = 1 << 15;

struct ModeName {
  ColourMode mode;
  const char* name;
};
constexpr std::array<ModeName, 8> kModeNames{{{ColourMode::Robot, "robot"},
                                              {ColourMode::Sensor, "sensor"},
                                              {ColourMode::Height, "height"},
                                              {ColourMode::Rgb, "rgb"},
                                              {ColourMode::Intensity, "intensity"},
                                              {ColourMode::TruthGhosts, "truth"},
                                              {ColourMode::HandLabels, "labels"},
                                              {ColourMode::FilterOutcome, "outcome"}}};

/// Every point in its frame's colour (table[f] for frame f): each frame's run filled.
void paintByFrame(const Session& s, const std::vector<Rgb8>& table, std::vector<std::uint8_t>& rgba) {
  rgba.resize(4 * s.pointCount());
  std::uint8_t* out = rgba.data();
  const auto& frames = s.frames();
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, frames.size()), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t f = r.begin(); f != r.end(); ++f) {
      const Rgb8 c = table[f];
      std::uint8_t* p = out + 4 * frames[f].offset;
      for (std::size_t i = 0; i < frames[f].count; ++i, p += 4) putColour(p, c);
    }
  });
}

/// Point i = table[key(i)] for every point, in parallel (key(i) < table.size()), and a
/// histogram of the (byte-valued) key in the same pass.
template <class Key>
std::array<std::size_t, 256> paintAndCount(std::size_t n, const std::vector<Rgb8>& table, Key key,
                                           std::vector<std::uint8_t>& rgba) {
  rgba.resize(4 * n);
  std::uint8_t* out = rgba.data();
  tbb::combinable<std::array<std::size_t, 256>> local([] { return std::array<std::size_t, 256>{}; });
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
    auto& h = local.local();
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const auto k = key(i);
      ++h[k];
      putColour(out + 4 * i, table[k]);
    }
  });
  std::array<std::size_t, 256> total{};
  local.combine_each([&](const std::array<std::size_t, 256>& h) {
    for (std::size_t k = 0; k < 256; ++k) total[k] += h[k];
  });
  return total;
}

void addEntry(Legend& legend, Rgb8 colour, std::string label, std::size_t count) {
  if (count > 0) legend.entries.push_back({colour, std::move(label), count});
}

/// Robot of each frame.
std::vector<int> frameRobots(const Session& s) {
  std::vector<int> r(s.frames().size());
  for (std::size_t f = 0; f < r.size(); ++f) r[f] = s.frames()[f].meta.robot;
  return r;
}

std::string robotName(const Session& s, int r) {
  if (r >= 0 && std::size_t(r) < s.robots.size() && !s.robots[std::size_t(r)].name.empty())
    return s.robots[std::size_t(r)].name;
  return "robot " + std::to_string(r);
}

Rgb8 robotColour(const Session& s, int r) {
  if (r >= 0 && std::size_t(r) < s.robots.size()) return s.robots[std::size_t(r)].displayColour;
  return palette::kUnknownMuted;
}

void paintByLabels(const Session& s, const LabelLayer& layer, const char* title, const char* unknownName, Colouring& c) {
  c.legend = {};
  c.legend.title = title;
  const auto table = labelColourTable(s);
  const LabelCode* codes = layer.codes.data();
  const std::size_t n = s.pointCount();
  const auto h = paintAndCount(n, table, [codes](std::size_t i) { return codes[i]; }, c.rgba);
  const LabelClasses& classes = s.classes();
  const std::string ghost = classes.ofRole(ClassRole::Ghost).name;
  for (int code = label::kGhostBase; code < label::kOtherBase; ++code)
    addEntry(c.legend, table[std::size_t(code)], ghost + " of " + robotName(s, label::ghostRobot(LabelCode(code))),
             h[std::size_t(code)]);
  for (const LabelClassDef* o : classes.others()) addEntry(c.legend, table[o->code], o->name, h[o->code]);
  addEntry(c.legend, table[label::kStatic], classes.ofRole(ClassRole::Static).name, h[label::kStatic]);
  // The unknown entry counts the codes of no class as well (none are made by GhostLab).
  std::size_t unknownCount = h[label::kUnknown];
  for (int code = label::kOtherBase + int(classes.others().size()); code < 256; ++code) unknownCount += h[std::size_t(code)];
  const std::string unknownLabel = std::string(unknownName) == "unknown" ? classes.ofRole(ClassRole::Unknown).name : unknownName;
  addEntry(c.legend, table[label::kUnknown], unknownLabel, unknownCount);
}

}  // namespace

/// Label-code colour table shared by the truth and hand-label modes: the colours of the
/// session's class file (built in: static muted, unknown darker), ghosts of robot r in r's
/// colour unless the ghost class has a colour of its own; a code of no class as unknown.
std::vector<Rgb8> labelColourTable(const Session& s) {
  const LabelClasses& classes = s.classes();
  const Rgb8 unknown = classes.ofRole(ClassRole::Unknown).colour.value_or(palette::kUnknownMuted);
  std::vector<Rgb8> t(256, unknown);
  t[label::kStatic] = classes.ofRole(ClassRole::Static).colour.value_or(palette::kStaticMuted);
  const auto& ghost = classes.ofRole(ClassRole::Ghost).colour;
  for (int code = label::kGhostBase; code < label::kOtherBase; ++code)
    t[std::size_t(code)] = ghost ? *ghost : palette::vividRobotColour(s, label::ghostRobot(LabelCode(code)));
  for (const LabelClassDef* c : classes.others()) t[c->code] = c->colour.value_or(unknown);
  return t;
}

const std::vector<ColourMode>& allColourModes() {
  static const std::vector<ColourMode> modes = [] {
    std::vector<ColourMode> m;
    for (const auto& e : kModeNames) m.push_back(e.mode);
    return m;
  }();
  return modes;
}

const char* toString(ColourMode mode) {
  for (const auto& e : kModeNames)
    if (e.mode == mode) return e.name;
  return "?";
}

ColourMode parseColourMode(std::string_view name) {
  for (const auto& e : kModeNames)
    if (name == e.name) return e.mode;
  std::string valid;
  for (const auto& e : kModeNames) valid += std::string(valid.empty() ? "" : ", ") + e.name;
  throw std::invalid_argument("unknown colour mode '" + std::string(name) + "' (expected one of: " + valid + ")");
}

namespace palette {
Rgb8 sensorColour(SensorKind kind) {
  switch (kind) {
    case SensorKind::DownLaser: return {31, 119, 180};
    case SensorKind::UpLaser: return {255, 127, 14};
    case SensorKind::Stereo: return {44, 160, 44};
    case SensorKind::MirrorLaser: return {148, 103, 189};
    case SensorKind::Laser2D: return {23, 190, 207};
    case SensorKind::Lidar3D: return {214, 39, 40};
    case SensorKind::DepthCamera: return {188, 189, 34};
    case SensorKind::Unknown: break;
  }
  return {140, 140, 140};
}

Rgb8 heightRamp(float t) {
  // Viridis, sampled at 9 stops and interpolated linearly.
  static constexpr std::array<Rgb8, 9> stops{{{68, 1, 84}, {71, 44, 122}, {59, 81, 139}, {44, 113, 142},
                                              {33, 144, 141}, {39, 173, 129}, {92, 200, 99}, {170, 220, 50},
                                              {253, 231, 37}}};
  if (!(t > 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const float x = t * float(stops.size() - 1);
  const std::size_t k = std::min<std::size_t>(std::size_t(x), stops.size() - 2);
  const float f = x - float(k);
  auto mix = [f](std::uint8_t a, std::uint8_t b) { return std::uint8_t(std::lround(a + (b - a) * f)); };
  return {mix(stops[k].r, stops[k + 1].r), mix(stops[k].g, stops[k + 1].g), mix(stops[k].b, stops[k + 1].b)};
}

Rgb8 vividRobotColour(const Session& s, int r) {
  const Rgb8 c = robotColour(s, r);
  const int hi = std::max({c.r, c.g, c.b}), lo = std::min({c.r, c.g, c.b});
  // Chroma under 40 of 255 reads as grey beside the muted greys of static and unknown.
  return hi - lo >= 40 ? c : teamColour(r);
}
}  // namespace palette

ColourMode firstLookColourMode(const Session& s) {
  if (s.hasTruth()) return ColourMode::TruthGhosts;
  if (s.hasHandLabels()) {
    const auto& codes = s.handLabels().codes;
    if (std::any_of(codes.begin(), codes.end(), [](LabelCode c) { return c != label::kUnknown; }))
      return ColourMode::HandLabels;
  }
  if (s.hasColour()) return ColourMode::Rgb;
  if (s.intensityVaries()) return ColourMode::Intensity;
  return ColourMode::Height;
}

static void paintByRobot(const Session& s, Colouring& c) {
  c.legend = {};
  c.legend.title = "Robot";
  const auto robots = frameRobots(s);
  std::vector<Rgb8> table(robots.size());
  for (std::size_t f = 0; f < robots.size(); ++f) table[f] = robotColour(s, robots[f]);
  paintByFrame(s, table, c.rgba);
  std::vector<std::size_t> counts(s.robots.size(), 0);
  for (const Frame& f : s.frames())
    if (f.meta.robot >= 0 && std::size_t(f.meta.robot) < counts.size()) counts[std::size_t(f.meta.robot)] += f.count;
  for (std::size_t r = 0; r < counts.size(); ++r) addEntry(c.legend, robotColour(s, int(r)), robotName(s, int(r)), counts[r]);
}

static void paintBySensor(const Session& s, Colouring& c) {
  c.legend = {};
  c.legend.title = "Sensor";
  const auto robots = frameRobots(s);
  auto kindOf = [&](int r) {
    return r >= 0 && std::size_t(r) < s.robots.size() ? s.robots[std::size_t(r)].sensor : SensorKind::Unknown;
  };
  std::vector<Rgb8> table(robots.size());
  for (std::size_t f = 0; f < robots.size(); ++f) table[f] = palette::sensorColour(kindOf(robots[f]));
  paintByFrame(s, table, c.rgba);
  std::array<std::size_t, kSensorKindCount> counts{};
  for (const Frame& f : s.frames()) counts[std::size_t(kindOf(f.meta.robot))] += f.count;
  for (int k = 0; k < kSensorKindCount; ++k)
    addEntry(c.legend, palette::sensorColour(SensorKind(k)), toString(SensorKind(k)), counts[std::size_t(k)]);
}

static void paintByHeight(const Session& s, float zMin, float zMax, Colouring& c) {
  // Height is along the session's up (z for robot teams, -y in a camera's optical frame).
  const UpFrame up = upFrame(s.up);
  const std::size_t axis = std::size_t(up.upAxis());
  const float sign = up.upSign();
  if (!(zMin < zMax)) {
    if (s.room && s.up == UpConvention::ZUp) {
      zMin = 0;
      zMax = s.room->size.z();
    } else if (!s.cloud().empty()) {
      const auto b = s.cloud().bounds();
      zMin = std::min(sign * b.min()[Eigen::Index(axis)], sign * b.max()[Eigen::Index(axis)]);
      zMax = std::max(sign * b.min()[Eigen::Index(axis)], sign * b.max()[Eigen::Index(axis)]);
    }
    if (!(zMin < zMax)) zMax = zMin + 1;
  }
  c.legend = {};
  c.legend.title = "Height (m)";
  constexpr int kBins = 256;
  std::vector<Rgb8> table(kBins);
  for (int k = 0; k < kBins; ++k) table[std::size_t(k)] = palette::heightRamp(float(k) / (kBins - 1));
  const float* xyz = s.cloud().xyz.data();
  const float scale = float(kBins - 1) / (zMax - zMin);
  auto bin = [xyz, zMin, scale, axis, sign](std::size_t i) {
    const float b = (sign * xyz[3 * i + axis] - zMin) * scale + 0.5f;
    return b > 0 ? (b < kBins - 1 ? std::size_t(b) : std::size_t(kBins - 1)) : std::size_t(0);  // NaN -> 0
  };
  const auto h = paintAndCount(s.pointCount(), table, bin, c.rgba);
  // Five legend bands over the ramp.
  constexpr int kBands = 5;
  for (int band = 0; band < kBands; ++band) {
    const int lo = band * kBins / kBands, hi = (band + 1) * kBins / kBands;
    std::size_t count = 0;
    for (int k = lo; k < hi; ++k) count += h[std::size_t(k)];
    const float z0 = zMin + (zMax - zMin) * float(band) / kBands, z1 = zMin + (zMax - zMin) * float(band + 1) / kBands;
    char label[64];
    std::snprintf(label, sizeof label, "%.2f - %.2f", z0, z1);
    addEntry(c.legend, table[std::size_t((lo + hi) / 2)], label, count);
  }
}

static void paintByRgb(const Session& s, Colouring& c) {
  c.legend = {};
  c.legend.title = "Sensor colour";
  const auto& src = s.cloud().rgb;
  const std::size_t n = s.pointCount();
  c.rgba.resize(4 * n);
  std::uint8_t* out = c.rgba.data();
  if (src.size() == 3 * n) {
    const std::uint8_t* in = src.data();
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, kGrain), [&](const tbb::blocked_range<std::size_t>& r) {
      for (std::size_t i = r.begin(); i != r.end(); ++i) putColour(out + 4 * i, Rgb8{in[3 * i], in[3 * i + 1], in[3 * i + 2]});
    });
  } else {  // no colour stored: the grey the model uses for colourless sensors
    for (std::size_t i = 0; i < n; ++i) putColour(out + 4 * i, Rgb8{128, 128, 128});
  }
  addEntry(c.legend, Rgb8{128, 128, 128}, "as scanned", n);
}

static void paintByIntensity(const Session& s, Colouring& c) {
  // The ramp spans the 1st to the 99th percentile (of at most ~100 K samples), so a few
  // retro-reflector returns do not squash every other point into the ramp's dark end.
  const auto& in = s.cloud().intensity;
  const std::size_t n = s.pointCount();
  std::vector<float> sample;
  const std::size_t stride = std::max<std::size_t>(1, n / 100000);
  for (std::size_t i = 0; i < in.size(); i += stride)
    if (std::isfinite(in[i])) sample.push_back(in[i]);
  float lo = 0, hi = 1;
  if (!sample.empty()) {
    auto at = [&](double q) {
      auto k = sample.begin() + std::ptrdiff_t(q * double(sample.size() - 1));
      std::nth_element(sample.begin(), k, sample.end());
      return *k;
    };
    lo = at(0.01);
    hi = at(0.99);
    if (!(lo < hi)) {
      const auto [mn, mx] = std::minmax_element(sample.begin(), sample.end());
      lo = *mn;
      hi = *mx;
    }
  }
  if (!(lo < hi)) hi = lo + 1;
  c.legend = {};
  c.legend.title = "Intensity";
  constexpr int kBins = 256;
  std::vector<Rgb8> table(kBins);
  for (int k = 0; k < kBins; ++k) table[std::size_t(k)] = palette::heightRamp(float(k) / (kBins - 1));
  const float scale = float(kBins - 1) / (hi - lo);
  auto bin = [&s, lo, scale](std::size_t i) {
    const float b = (s.cloud().intensityAt(i) - lo) * scale + 0.5f;
    return b > 0 ? (b < kBins - 1 ? std::size_t(b) : std::size_t(kBins - 1)) : std::size_t(0);  // NaN -> 0
  };
  const auto h = paintAndCount(n, table, bin, c.rgba);
  constexpr int kBands = 5;
  for (int band = 0; band < kBands; ++band) {
    const int b0 = band * kBins / kBands, b1 = (band + 1) * kBins / kBands;
    std::size_t count = 0;
    for (int k = b0; k < b1; ++k) count += h[std::size_t(k)];
    char label[64];
    std::snprintf(label, sizeof label, "%.3g - %.3g", lo + (hi - lo) * float(band) / kBands,
                  lo + (hi - lo) * float(band + 1) / kBands);
    addEntry(c.legend, table[std::size_t((b0 + b1) / 2)], label, count);
  }
}

static void paintByTruthGhosts(const Session& s, Colouring& c) {
  if (!s.hasTruth() || s.truth().size() != s.pointCount())
    throw std::invalid_argument("colour mode 'truth': the session '" + s.name + "' has no ground-truth labels");
  paintByLabels(s, s.truth(), "Ground truth", "unknown", c);
}

static void paintByHandLabels(const Session& s, Colouring& c) {
  if (s.hasHandLabels() && s.handLabels().size() == s.pointCount())
    return paintByLabels(s, s.handLabels(), "Hand labels", "unlabelled", c);
  LabelLayer none;
  none.codes.assign(s.pointCount(), label::kUnknown);
  paintByLabels(s, none, "Hand labels", "unlabelled", c);
}

static void paintByFilterOutcome(const Session& s, const Mask& keep, const LabelLayer& truth, Colouring& c) {
  const std::size_t n = s.pointCount();
  if (keep.size() != n)
    throw std::invalid_argument("colour mode 'outcome': the mask has " + std::to_string(keep.size()) +
                                " entries for " + std::to_string(n) + " points");
  if (truth.size() != n)
    throw std::invalid_argument("colour mode 'outcome': the truth has " + std::to_string(truth.size()) +
                                " labels for " + std::to_string(n) + " points");
  // Key = removed * 3 + class (0 unknown, 1 static, 2 ghost): positive = removed.
  enum : std::uint8_t { kKeptUnknown, kKeptStatic, kKeptGhost, kRemovedUnknown, kRemovedStatic, kRemovedGhost };
  std::vector<Rgb8> table{palette::kNoTruth,       palette::kTrueNegative,  palette::kFalseNegative,
                          palette::kNoTruth,       palette::kFalsePositive, palette::kTruePositive};
  const std::uint8_t* k = keep.data();
  const LabelCode* t = truth.codes.data();
  auto key = [k, t](std::size_t i) {
    const std::uint8_t cls = label::isGhost(t[i]) ? 2 : (label::isStatic(t[i]) ? 1 : 0);
    return std::uint8_t((k[i] ? 0 : 3) + cls);
  };
  c.legend = {};
  c.legend.title = "Filter outcome";
  const auto h = paintAndCount(n, table, key, c.rgba);
  addEntry(c.legend, palette::kTruePositive, "ghost removed (TP)", h[kRemovedGhost]);
  addEntry(c.legend, palette::kFalsePositive, "static removed (FP)", h[kRemovedStatic]);
  addEntry(c.legend, palette::kFalseNegative, "ghost kept (FN)", h[kKeptGhost]);
  addEntry(c.legend, palette::kTrueNegative, "static kept (TN)", h[kKeptStatic]);
  addEntry(c.legend, palette::kNoTruth, "no truth", h[kKeptUnknown] + h[kRemovedUnknown]);
}

void colourInto(const Session& s, ColourMode mode, const ColourOptions& o, Colouring& out) {
  switch (mode) {
    case ColourMode::Robot: return paintByRobot(s, out);
    case ColourMode::Sensor: return paintBySensor(s, out);
    case ColourMode::Height: return paintByHeight(s, o.zMin, o.zMax, out);
    case ColourMode::Rgb: return paintByRgb(s, out);
    case ColourMode::Intensity: return paintByIntensity(s, out);
    case ColourMode::TruthGhosts: return paintByTruthGhosts(s, out);
    case ColourMode::HandLabels: return paintByHandLabels(s, out);
    case ColourMode::FilterOutcome: {
      if (!o.keep) throw std::invalid_argument("colour mode 'outcome' needs a filter result (--filter NAME)");
      if (o.truth) return paintByFilterOutcome(s, *o.keep, *o.truth, out);
      if (!s.hasTruth())
        throw std::invalid_argument("colour mode 'outcome': the session '" + s.name + "' has no ground truth to judge against");
      return paintByFilterOutcome(s, *o.keep, s.truth(), out);
    }
  }
  throw std::invalid_argument("unknown colour mode");
}

Colouring colourBy(const Session& s, ColourMode mode, const ColourOptions& o) {
  Colouring c;
  colourInto(s, mode, o, c);
  return c;
}

Colouring colourByRobot(const Session& s) { return colourBy(s, ColourMode::Robot); }
Colouring colourBySensor(const Session& s) { return colourBy(s, ColourMode::Sensor); }
Colouring colourByHeight(const Session& s, float zMin, float zMax) {
  ColourOptions o;
  o.zMin = zMin;
  o.zMax = zMax;
  return colourBy(s, ColourMode::Height, o);
}
Colouring colourByRgb(const Session& s) { return colourBy(s, ColourMode::Rgb); }
Colouring colourByIntensity(const Session& s) { return colourBy(s, ColourMode::Intensity); }
Colouring colourByTruthGhosts(const Session& s) { return colourBy(s, ColourMode::TruthGhosts); }
Colouring colourByHandLabels(const Session& s) { return colourBy(s, ColourMode::HandLabels); }
Colouring colourByFilterOutcome(const Session& s, const Mask& keep, const LabelLayer& truth) {
  ColourOptions o;
  o.keep = &keep;
  o.truth = &truth;
  return colourBy(s, ColourMode::FilterOutcome, o);
}

}  // namespace ghostlab::ui
