#include "ui/state/AppState.h"

#include <fstream>
#include <set>
#include <utility>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/JsonReader.h"

namespace ghostlab::ui {

using nlohmann::json;

const char* toString(RightTab t) {
  switch (t) {
    case RightTab::Filters: return "filters";
    case RightTab::Metrics: return "metrics";
    case RightTab::Spotlights: return "spotlights";
    case RightTab::ColourBlocks: return "colour-blocks";
    case RightTab::Map: return "map";
    case RightTab::Runs: return "runs";
    case RightTab::Connect: return "connect";
    case RightTab::Labels: return "labels";
  }
  return "filters";
}

bool parseRightTab(const std::string& s, RightTab& out) {
  for (RightTab t : {RightTab::Filters, RightTab::Metrics, RightTab::Spotlights, RightTab::ColourBlocks, RightTab::Map, RightTab::Labels,
                     RightTab::Runs, RightTab::Connect})
    if (s == toString(t)) {
      out = t;
      return true;
    }
  return false;
}

namespace {

// The "panels" keys, one table for the writer and the reader.
constexpr std::pair<const char*, bool PanelsOpen::*> kPanelFlags[] = {
    {"data", &PanelsOpen::data},           {"right", &PanelsOpen::right},         {"timeline", &PanelsOpen::timeline},
    {"log", &PanelsOpen::log},             {"log_expanded", &PanelsOpen::logExpanded},
    {"status_bar", &PanelsOpen::statusBar}, {"legend", &PanelsOpen::legend},     {"tool_strip", &PanelsOpen::toolStrip},
    {"help", &PanelsOpen::help},           {"file_browser", &PanelsOpen::fileBrowser}};
constexpr std::pair<const char*, float PanelsOpen::*> kPanelWidths[] = {{"data_width", &PanelsOpen::dataWidth},
                                                                        {"right_width", &PanelsOpen::rightWidth}};

json panelsJson(const PanelsOpen& p) {
  json j;
  for (const auto& [key, flag] : kPanelFlags) j[key] = p.*flag;
  for (const auto& [key, width] : kPanelWidths) j[key] = p.*width;
  return j;
}

// Reads the keys of `j` into fields, refusing unknown keys so a typo in a state file is
// reported rather than ignored.
class Reader {
 public:
  Reader(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "expected a JSON object");
  }
  template <class T>
  void get(const char* key, T& out) {
    seen_.insert(key);
    if (!j_.contains(key)) return;
    // get<T> converts numbers unchecked: a selected point of -3.2 was undefined behaviour,
    // one of 2^40 wrapped (found by reading; tests/fuzz/regressions/ui_state).
    if (!io::numbersFit<T>(j_.at(key))) fail(key, "bad value: a number that is not whole or is out of range");
    try {
      out = j_.at(key).get<T>();
    } catch (const json::exception& e) {
      fail(key, std::string("bad value: ") + e.what());
    }
  }
  const json* sub(const char* key) {
    seen_.insert(key);
    return j_.contains(key) ? &j_.at(key) : nullptr;
  }
  void finish() {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) fail(it.key(), "unknown key");
  }
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw std::invalid_argument(where_ + (key.empty() ? "" : ": key \"" + key + "\"") + ": " + why);
  }
  const std::string& where() const { return where_; }

 private:
  const json& j_;
  std::string where_;
  std::set<std::string> seen_;
};

PanelsOpen readPanels(const json& j, const std::string& where) {
  PanelsOpen p;
  Reader pr(j, where);
  for (const auto& [key, flag] : kPanelFlags) pr.get(key, p.*flag);
  for (const auto& [key, width] : kPanelWidths) {
    pr.get(key, p.*width);
    if (!(p.*width >= kMinSidePanelWidth && p.*width <= kMaxSidePanelWidth))
      pr.fail(key, "must be in [" + std::to_string(int(kMinSidePanelWidth)) + ", " + std::to_string(int(kMaxSidePanelWidth)) + "] pixels");
  }
  pr.finish();
  return p;
}

json parseJson(const std::string& text, const std::string& source) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw std::invalid_argument(source + ": not JSON: " + e.what());
  }
}
}  // namespace

std::string panelsToJson(const PanelsOpen& p) { return panelsJson(p).dump(2); }

PanelsOpen panelsFromJson(const std::string& text, const std::string& source) {
  return readPanels(parseJson(text, source), source);
}

std::string toJson(const AppState& s) {
  json j;
  j["panels"] = panelsJson(s.panels);
  j["right_tab"] = toString(s.rightTab);
  j["colour_mode"] = s.colourMode;
  j["point_size"] = s.pointSize;
  if (!s.robotShown.empty()) {
    std::vector<bool> v(s.robotShown.begin(), s.robotShown.end());
    j["robots_shown"] = v;
  }
  json sensors;
  for (int k = 0; k < kSensorKindCount; ++k) sensors[toString(SensorKind(k))] = s.sensorShown[std::size_t(k)];
  j["sensors_shown"] = sensors;
  j["labels_shown"] = {{"unknown", s.labelsShown.unknown}, {"static", s.labelsShown.staticPts}, {"ghost", s.labelsShown.ghosts}};
  if (!s.labelsShown.others.empty())
    j["labels_shown"]["others"] = std::vector<bool>(s.labelsShown.others.begin(), s.labelsShown.others.end());
  j["labels_from_hand"] = s.labelsFromHand;
  j["show"] = {{"trajectories", s.showTrajectories}, {"bodies", s.showBodies}, {"floor_plane", s.showFloorPlane}};
  if (s.time < 1e29) j["time"] = s.time;
  j["play_speed"] = s.playSpeed;
  j["playing"] = s.playing;
  j["view"] = s.view;
  if (!s.up.empty()) j["up"] = s.up;
  if (s.camera) {
    const auto& c = *s.camera;
    j["camera"] = {{"position", {c.position.x(), c.position.y(), c.position.z()}},
                   {"focal_point", {c.focalPoint.x(), c.focalPoint.y(), c.focalPoint.z()}},
                   {"view_up", {c.viewUp.x(), c.viewUp.y(), c.viewUp.z()}},
                   {"view_angle", c.viewAngleDeg}};
  }
  if (!s.selectedPoints.empty()) j["selection"]["points"] = s.selectedPoints;
  if (s.selectedBox) {
    const auto& b = *s.selectedBox;
    j["selection"]["box"] = {b.min().x(), b.min().y(), b.min().z(), b.max().x(), b.max().y(), b.max().z()};
  }
  j["tools"] = {{"tool", s.tools.tool},
                {"mode", s.tools.mode},
                {"visible_only", s.tools.visibleOnly},
                {"brush_radius", s.tools.brushRadius},
                {"grow_radius", s.tools.growRadius}};
  if (!s.filterName.empty()) j["filter"] = s.filterName;
  if (!s.filterParamsJson.empty()) j["filter_params"] = json::parse(s.filterParamsJson);
  return j.dump(2);
}

AppState appStateFromJson(const std::string& text, const std::string& source) {
  const json j = parseJson(text, source);
  AppState s;
  Reader r(j, source);
  if (const json* p = r.sub("panels")) s.panels = readPanels(*p, source + ": panels");
  std::string tab = toString(s.rightTab);
  r.get("right_tab", tab);
  if (!parseRightTab(tab, s.rightTab)) r.fail("right_tab", "unknown tab \"" + tab + "\" (filters, metrics, spotlights, colour-blocks, map, labels, runs, connect)");
  r.get("colour_mode", s.colourMode);
  r.get("point_size", s.pointSize);
  if (!(s.pointSize >= 1 && s.pointSize <= 20)) r.fail("point_size", "must be in [1, 20]");
  std::vector<bool> robots;
  r.get("robots_shown", robots);
  s.robotShown.assign(robots.begin(), robots.end());
  if (const json* p = r.sub("sensors_shown")) {
    Reader sr(*p, source + ": sensors_shown");
    for (int k = 0; k < kSensorKindCount; ++k) {
      bool v = s.sensorShown[std::size_t(k)];
      sr.get(toString(SensorKind(k)), v);
      s.sensorShown[std::size_t(k)] = v;
    }
    sr.finish();
  }
  if (const json* p = r.sub("labels_shown")) {
    Reader lr(*p, source + ": labels_shown");
    lr.get("unknown", s.labelsShown.unknown);
    lr.get("static", s.labelsShown.staticPts);
    lr.get("ghost", s.labelsShown.ghosts);
    std::vector<bool> others;
    lr.get("others", others);
    s.labelsShown.others.assign(others.begin(), others.end());
    lr.finish();
  }
  r.get("labels_from_hand", s.labelsFromHand);
  if (const json* p = r.sub("show")) {
    Reader sr(*p, source + ": show");
    sr.get("trajectories", s.showTrajectories);
    sr.get("bodies", s.showBodies);
    sr.get("floor_plane", s.showFloorPlane);
    sr.finish();
  }
  r.get("time", s.time);
  r.get("play_speed", s.playSpeed);
  if (!(s.playSpeed > 0 && s.playSpeed <= 100)) r.fail("play_speed", "must be in (0, 100]");
  r.get("playing", s.playing);
  r.get("view", s.view);
  r.get("up", s.up);
  if (UpConvention u; !s.up.empty() && !parseUpConvention(s.up, u))
    r.fail("up", "unknown up \"" + s.up + "\" (" + upConventionNames() + ")");
  if (const json* p = r.sub("camera")) {
    Reader cr(*p, source + ": camera");
    CameraPose c;
    auto vec3 = [&](const char* key, Eigen::Vector3d& v) {
      std::vector<double> t{v.x(), v.y(), v.z()};
      cr.get(key, t);
      if (t.size() != 3) cr.fail(key, "needs 3 numbers");
      v = Eigen::Vector3d(t[0], t[1], t[2]);
    };
    vec3("position", c.position);
    vec3("focal_point", c.focalPoint);
    vec3("view_up", c.viewUp);
    if ((c.position - c.focalPoint).norm() < 1e-9) cr.fail("position", "equals focal_point");
    if (c.viewUp.norm() < 1e-9) cr.fail("view_up", "is zero");
    cr.get("view_angle", c.viewAngleDeg);
    if (!(c.viewAngleDeg > 1 && c.viewAngleDeg < 170)) cr.fail("view_angle", "must be in (1, 170)");
    cr.finish();
    s.camera = c;
  }
  if (const json* p = r.sub("selection")) {
    Reader sr(*p, source + ": selection");
    sr.get("points", s.selectedPoints);
    std::vector<float> b;
    sr.get("box", b);
    if (!b.empty()) {
      if (b.size() != 6) sr.fail("box", "needs 6 numbers: xmin ymin zmin xmax ymax zmax");
      s.selectedBox = Eigen::AlignedBox3f(Eigen::Vector3f(b[0], b[1], b[2]), Eigen::Vector3f(b[3], b[4], b[5]));
    }
    sr.finish();
  }
  if (const json* p = r.sub("tools")) {
    Reader tr(*p, source + ": tools");
    tr.get("tool", s.tools.tool);
    tr.get("mode", s.tools.mode);
    tr.get("visible_only", s.tools.visibleOnly);
    tr.get("brush_radius", s.tools.brushRadius);
    tr.get("grow_radius", s.tools.growRadius);
    tr.finish();
    const std::set<std::string> tools{"orbit", "rectangle", "lasso", "brush", "box"}, modes{"replace", "add", "subtract"};
    if (!tools.count(s.tools.tool)) tr.fail("tool", "unknown tool \"" + s.tools.tool + "\" (orbit, rectangle, lasso, brush, box)");
    if (!modes.count(s.tools.mode)) tr.fail("mode", "unknown mode \"" + s.tools.mode + "\" (replace, add, subtract)");
    if (!(s.tools.brushRadius >= 1 && s.tools.brushRadius <= 400)) tr.fail("brush_radius", "must be in [1, 400] pixels");
    if (!(s.tools.growRadius > 0)) tr.fail("grow_radius", "must be positive");
  }
  r.get("filter", s.filterName);
  if (const json* p = r.sub("filter_params")) s.filterParamsJson = p->dump();
  r.finish();
  return s;
}

AppState readAppState(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::invalid_argument(path + ": cannot open the UI state file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return appStateFromJson(ss.str(), path);
}

}  // namespace ghostlab::ui
