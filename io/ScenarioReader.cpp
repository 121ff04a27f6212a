#include "io/ScenarioReader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/sim/ScenarioFamily.h"
#include "io/AssetPaths.h"
#include "io/JsonReader.h"

namespace ghostlab::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace ghostlab::sim;

/// Reads one JSON object's keys with type checks; every error names the file and the key,
/// and keys nobody asked for are errors too (a typo must not pass silently).
class ObjectReader {
 public:
  ObjectReader(const json& j, std::string source, std::string path)
      : j_(j), source_(std::move(source)), path_(std::move(path)) {
    if (!j_.is_object())
      throw std::runtime_error(source_ + (path_.empty() ? ": the file must hold a JSON object"
                                                        : ": key '" + path_ + "': expected an object"));
  }

  bool has(const std::string& k) {
    seen_.insert(k);
    return j_.contains(k);
  }
  const json& at(const std::string& k) {
    seen_.insert(k);
    return j_.at(k);
  }
  std::string key(const std::string& k) const { return path_.empty() ? k : path_ + "." + k; }

  [[noreturn]] void failKey(const std::string& k, const std::string& what) const {
    throw std::runtime_error(source_ + ": key '" + key(k) + "': " + what);
  }

  void number(const std::string& k, double& out) {
    if (!has(k)) return;
    if (!at(k).is_number()) failKey(k, "expected a number");
    out = at(k).get<double>();
  }
  void number(const std::string& k, float& out) {
    double d = out;
    number(k, d);
    out = float(d);
  }
  void integer(const std::string& k, int& out) {
    if (!has(k)) return;
    if (!at(k).is_number_integer()) failKey(k, "expected an integer");
    const auto i = wholeNumberIn(at(k), std::numeric_limits<int>::min(), std::numeric_limits<int>::max());
    if (!i) failKey(k, "expected an integer, found " + at(k).dump() + ", outside the range of an int");
    out = int(*i);
  }
  void boolean(const std::string& k, bool& out) {
    if (!has(k)) return;
    if (!at(k).is_boolean()) failKey(k, "expected true or false");
    out = at(k).get<bool>();
  }
  void text(const std::string& k, std::string& out) {
    if (!has(k)) return;
    if (!at(k).is_string()) failKey(k, "expected a string");
    out = at(k).get<std::string>();
  }
  template <int N, class V>
  void vec(const std::string& k, V& out) {
    if (!has(k)) return;
    const json& a = at(k);
    if (!a.is_array() || a.size() != N) failKey(k, "expected an array of " + std::to_string(N) + " numbers");
    for (int i = 0; i < N; ++i) {
      if (!a[std::size_t(i)].is_number()) failKey(k, "expected an array of " + std::to_string(N) + " numbers");
      out[i] = static_cast<typename V::Scalar>(a[std::size_t(i)].get<double>());
    }
  }
  void colour(const std::string& k, Rgb8& out) {
    if (!has(k)) return;
    const json& a = at(k);
    auto bad = [&] { failKey(k, "expected [r, g, b] with integers 0 to 255"); };
    if (!a.is_array() || a.size() != 3) bad();
    int c[3];
    for (int i = 0; i < 3; ++i) {
      const auto v = wholeNumberIn(a[std::size_t(i)], 0, 255);
      if (!v) bad();
      c[i] = int(*v);
    }
    out = {std::uint8_t(c[0]), std::uint8_t(c[1]), std::uint8_t(c[2])};
  }
  template <class E>
  void choice(const std::string& k, E& out, const std::vector<std::pair<const char*, E>>& names) {
    std::string s;
    text(k, s);
    if (s.empty() && !j_.contains(k)) return;
    std::string list;
    for (const auto& [n, v] : names) {
      if (s == n) {
        out = v;
        return;
      }
      list += (list.empty() ? "" : ", ") + std::string(n);
    }
    failKey(k, "unknown value '" + s + "' (expected one of: " + list + ")");
  }
  ObjectReader child(const std::string& k) { return ObjectReader(at(k), source_, key(k)); }
  const json& array(const std::string& k) {
    if (!at(k).is_array()) failKey(k, "expected an array");
    return at(k);
  }
  ObjectReader element(const std::string& k, std::size_t i) {
    return ObjectReader(at(k)[i], source_, key(k) + "[" + std::to_string(i) + "]");
  }
  const std::string& source() const { return source_; }

  /// Fails on the first key that was never asked for.
  void finish() const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!seen_.count(it.key())) failKey(it.key(), "unknown key");
  }

 private:
  const json& j_;
  std::string source_, path_;
  std::set<std::string> seen_;
};

void readLook(ObjectReader r, SurfaceLook& l) {
  r.colour("colour", l.colour);
  r.colour("colour2", l.colour2);
  r.choice<TextureKind>("texture", l.texture,
                        {{"plain", TextureKind::Plain}, {"checker", TextureKind::Checker}, {"speckle", TextureKind::Speckle}});
  r.number("cell", l.cell);
  r.number("density", l.density);
  r.number("reflectance", l.reflectance);
  r.finish();
}

void readRoom(ObjectReader r, RoomSpec& room) {
  r.vec<3>("size", room.size);
  if (r.has("walls")) readLook(r.child("walls"), room.walls);
  if (r.has("floor")) readLook(r.child("floor"), room.floor);
  if (r.has("ceiling")) readLook(r.child("ceiling"), room.ceiling);
  if (r.has("obstacles")) {
    const json& a = r.array("obstacles");
    room.obstacles.clear();
    for (std::size_t i = 0; i < a.size(); ++i) {
      ObjectReader o = r.element("obstacles", i);
      ObstacleSpec ob;
      o.text("name", ob.name);
      o.choice<ObstacleSpec::Shape>("shape", ob.shape,
                                    {{"box", ObstacleSpec::Shape::Box}, {"table", ObstacleSpec::Shape::Table}});
      if (!o.has("min") || !o.has("max")) o.failKey("min", "an obstacle needs 'min' and 'max' corners");
      Eigen::Vector3f lo, hi;
      o.vec<3>("min", lo);
      o.vec<3>("max", hi);
      if ((hi - lo).minCoeff() <= 0) o.failKey("max", "must exceed 'min' on every axis");
      ob.box = Eigen::AlignedBox3f(lo, hi);
      if (o.has("look")) readLook(o.child("look"), ob.look);
      o.number("table_top", ob.tableTop);
      o.number("table_leg", ob.tableLeg);
      o.finish();
      room.obstacles.push_back(std::move(ob));
    }
  }
  r.finish();
}

void readSensor(ObjectReader& r, RobotSpec& robot) {
  SensorSpec& s = robot.sensor;
  r.vec<3>("position", s.position);
  r.number("pitch_deg", s.pitchDeg);
  r.number("yaw_deg", s.yawDeg);
  switch (s.kind) {
    case SensorKind::DownLaser:
    case SensorKind::UpLaser:
      r.number("fov_deg", s.laser.fovDeg);
      r.number("step_deg", s.laser.stepDeg);
      r.number("range_m", s.laser.maxRange);
      r.number("noise_m", s.laser.rangeNoise);
      break;
    case SensorKind::Stereo:
      r.number("fov_deg", s.stereo.hfovDeg);
      r.integer("columns", s.stereo.columns);
      r.integer("rows", s.stereo.rows);
      r.number("range_m", s.stereo.maxRange);
      r.number("depth_noise", s.stereo.depthNoise);
      break;
    case SensorKind::MirrorLaser:
      r.number("fov_deg", s.mirror.fovDeg);
      r.number("step_deg", s.mirror.stepDeg);
      r.number("mirror_min_deg", s.mirror.mirrorMinDeg);
      r.number("mirror_max_deg", s.mirror.mirrorMaxDeg);
      r.number("mirror_step_deg", s.mirror.mirrorStepDeg);
      r.number("mirror_offset_m", s.mirror.mirrorOffset);
      r.number("range_m", s.mirror.maxRange);
      r.number("noise_m", s.mirror.rangeNoise);
      break;
    case SensorKind::Unknown:
    case SensorKind::Laser2D:
    case SensorKind::Lidar3D:
    case SensorKind::DepthCamera:
      break;
  }
  r.finish();
}

RobotSpec readRobot(ObjectReader r, int index) {
  SensorKind kind = SensorKind::DownLaser;
  if (!r.has("sensor")) r.failKey("sensor", "every robot needs a sensor");
  {
    ObjectReader peek(r.at("sensor"), r.source(), r.key("sensor"));
    std::string k;
    peek.text("kind", k);
    if (!parseSensorKind(k, kind) || int(kind) > int(SensorKind::MirrorLaser))
      peek.failKey("kind", "unknown sensor '" + k + "' (expected down-laser, up-laser, stereo or mirror-laser)");
  }
  RobotSpec robot = teamRobot(index, kind);
  r.text("name", robot.name);
  {
    ObjectReader s = r.child("sensor");
    std::string k;
    s.text("kind", k);
    readSensor(s, robot);
  }
  r.colour("display_colour", robot.displayColour);
  if (r.has("body")) {
    ObjectReader b = r.child("body");
    RobotBody& body = robot.body;
    b.vec<3>("size", body.size);
    b.number("wheel_clearance", body.wheelClearance);
    b.vec<3>("mast_size", body.mastSize);
    b.number("beacon_radius", body.beaconRadius);
    b.number("beacon_height", body.beaconHeight);
    if (b.has("colours")) {
      ObjectReader c = b.child("colours");
      const char* sides[5] = {"front", "back", "left", "right", "top"};
      for (int i = 0; i < 5; ++i) c.colour(sides[i], body.colours[std::size_t(i)]);
      c.finish();
    }
    b.finish();
  }
  if (r.has("body_look")) readLook(r.child("body_look"), robot.bodyLook);
  if (r.has("phase")) {
    double p = 0;
    r.number("phase", p);
    robot.phase = p;
  }
  if (r.has("waypoints")) {
    const json& a = r.array("waypoints");
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (!a[i].is_array() || a[i].size() != 2 || !a[i][0].is_number() || !a[i][1].is_number())
        r.failKey("waypoints", "expected [[x, y], ...]");
      robot.waypoints.emplace_back(a[i][0].get<double>(), a[i][1].get<double>());
    }
  }
  r.finish();
  return robot;
}

ScenarioSpec readScenario(ObjectReader r) {
  ScenarioSpec s;
  r.text("name", s.name);
  if (r.has("room")) readRoom(r.child("room"), s.room);
  if (!r.has("robots")) r.failKey("robots", "missing (a team needs 1 to 8 robots)");
  const json& robots = r.array("robots");
  for (std::size_t i = 0; i < robots.size(); ++i) s.robots.push_back(readRobot(r.element("robots", i), int(i)));
  if (r.has("track")) {
    ObjectReader t = r.child("track");
    t.choice<TrackKind>("kind", s.track.kind,
                        {{"oval", TrackKind::Oval}, {"figure8", TrackKind::Figure8}, {"waypoints", TrackKind::Waypoints}});
    t.vec<2>("centre", s.track.centre);
    t.vec<2>("radii", s.track.radii);
    t.number("laps", s.track.laps);
    t.number("speed", s.track.speed);
    t.boolean("stop_and_scan", s.track.stopAndScan);
    t.integer("scans", s.track.scans);
    t.number("scan_seconds", s.track.scanSeconds);
    t.finish();
  }
  r.number("frame_rate", s.frameRate);
  if (r.has("odometry")) {
    ObjectReader o = r.child("odometry");
    o.number("scale_sigma", s.odometry.scaleSigma);
    o.number("drift_deg_per_m_sigma", s.odometry.driftDegPerMetreSigma);
    o.number("trans_noise", s.odometry.transNoise);
    o.number("rot_noise_deg", s.odometry.rotNoiseDeg);
    o.finish();
  }
  if (r.has("measurements")) {
    ObjectReader m = r.child("measurements");
    m.number("rate_hz", s.measurement.rateHz);
    m.number("sigma_xy", s.measurement.sigmaXY);
    m.number("sigma_theta_deg", s.measurement.sigmaThetaDeg);
    m.finish();
  }
  r.integer("max_frames_per_robot", s.maxFramesPerRobot);
  r.finish();
  return s;
}

fs::path scenarioDir() { return assetsDir() / "scenarios"; }

bool looksLikeName(const std::string& s) {
  return !s.empty() && s.find('/') == std::string::npos && !(s.size() > 5 && s.ends_with(".json"));
}

}  // namespace

ScenarioSpec parseScenario(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::runtime_error(source + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  ScenarioSpec s = readScenario(ObjectReader(j, source, ""));
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    // validate() says "scenario: <key> ..."; name the file instead.
    std::string what = e.what();
    if (what.rfind("scenario: ", 0) == 0) what = what.substr(10);
    throw std::runtime_error(source + ": " + what);
  }
  return s;
}

std::vector<std::string> scenarioNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(scenarioDir(), ec))
    if (e.is_regular_file() && e.path().extension() == ".json") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

namespace {
bool wholeNumber(const std::string& s, std::uint64_t& out) {
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
  try {
    out = std::stoull(s);
  } catch (const std::exception&) {
    return false;
  }
  return true;
}
}  // namespace

bool parseFamilyName(const std::string& name, std::uint64_t& seed) {
  if (name.rfind("family:", 0) != 0) return false;
  if (!wholeNumber(name.substr(7), seed))
    throw std::runtime_error("'" + name + "': the family seed '" + name.substr(7) + "' is not a whole number");
  return true;
}

SimulationRequest parseSimPath(const std::string& arg) {
  std::string rest = arg.rfind("sim:", 0) == 0 ? arg.substr(4) : arg;
  SimulationRequest req;
  std::string seedText;
  if (rest.rfind("family:", 0) == 0) {
    const std::string tail = rest.substr(7);
    const auto colon = tail.find(':');
    const std::string familySeed = tail.substr(0, colon);
    std::uint64_t fs = 0;
    if (!wholeNumber(familySeed, fs))
      throw std::runtime_error(arg + ": the family seed '" + familySeed + "' is not a whole number");
    req.seed = fs;
    rest = "family:" + familySeed;
    if (colon != std::string::npos) seedText = tail.substr(colon + 1), seedText = seedText.empty() ? "?" : seedText;
  } else if (const auto colon = rest.find(':'); colon != std::string::npos) {
    seedText = rest.substr(colon + 1);
    if (seedText.empty()) seedText = "?";
    rest = rest.substr(0, colon);
  }
  if (!seedText.empty() && !wholeNumber(seedText, req.seed))
    throw std::runtime_error(arg + ": seed '" + seedText + "' is not a whole number");
  if (rest.empty()) throw std::runtime_error(arg + ": no scenario name after 'sim:'");
  req.spec = loadScenario(rest);
  return req;
}

sim::ScenarioSpec loadScenario(const std::string& nameOrPath) {
  if (std::uint64_t seed = 0; parseFamilyName(nameOrPath, seed)) {
    sim::FamilyDraw draw = sim::drawFamily(seed);
    draw.spec.notes = draw.summary;
    return draw.spec;
  }
  fs::path file;
  if (looksLikeName(nameOrPath)) {
    file = scenarioDir() / (nameOrPath + ".json");
    if (!fs::is_regular_file(file)) {
      std::string list;
      for (const std::string& n : scenarioNames()) list += (list.empty() ? "" : ", ") + n;
      throw std::runtime_error("unknown scenario '" + nameOrPath + "' (known: " + list + ")");
    }
  } else {
    file = nameOrPath;
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot open scenario file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseScenario(ss.str(), file.string());
}

}  // namespace ghostlab::io
