#include "io/SessionManifest.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/JsonReader.h"

namespace ghostlab::io {

using nlohmann::json;

namespace {

// ---- writing ----

void requireFinite(double v, const std::string& where) {
  if (!std::isfinite(v)) throw std::invalid_argument("session manifest: " + where + " is not a finite number");
}

json pose(const Pose2& p, const std::string& where) {
  requireFinite(p.x, where + ".x");
  requireFinite(p.y, where + ".y");
  requireFinite(p.theta, where + ".theta");
  return json{{"x", p.x}, {"y", p.y}, {"theta", p.theta}};
}

json matrix3(const Eigen::Matrix3d& m, const std::string& where) {
  json a = json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      requireFinite(m(r, c), where);
      a.push_back(m(r, c));
    }
  return a;
}

json isometry(const Eigen::Isometry3d& t, const std::string& where) {
  json tr = json::array();
  for (int i = 0; i < 3; ++i) {
    requireFinite(t.translation()[i], where);
    tr.push_back(t.translation()[i]);
  }
  return json{{"translation", tr}, {"rotation", matrix3(t.linear(), where)}};
}

json vec3f(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }
json rgb(const Rgb8& c) { return json::array({c.r, c.g, c.b}); }

json robotJson(const Robot& r) {
  const std::string where = "robot " + std::to_string(r.id);
  json colours = json::array();
  for (const Rgb8& c : r.body.colours) colours.push_back(rgb(c));
  json j{{"id", r.id},
              {"name", r.name},
              {"sensor", toString(r.sensor)},
              {"display_colour", rgb(r.displayColour)},
              {"mount", isometry(r.mount, where + " mount")},
              {"body",
               {{"size", vec3f(r.body.size)},
                {"wheel_clearance", r.body.wheelClearance},
                {"mast_size", vec3f(r.body.mastSize)},
                {"beacon_radius", r.body.beaconRadius},
                {"beacon_height", r.body.beaconHeight},
                {"colours", colours}}}};
  if (!r.hasBody) j["has_body"] = false;  // a lone sensor; left out (true) for robots
  if (!r.body.centre.isZero()) j["body"]["centre"] = json::array({r.body.centre.x(), r.body.centre.y()});  // left out when 0
  return j;
}

json roomJson(const Room& room) {
  json obstacles = json::array();
  for (const Obstacle& o : room.obstacles)
    obstacles.push_back(
        {{"name", o.name}, {"min", vec3f(o.box.min())}, {"max", vec3f(o.box.max())}, {"colour", rgb(o.colour)}});
  return json{{"size", vec3f(room.size)}, {"obstacles", obstacles}};
}

json frameJson(const ManifestFrame& f, std::size_t i) {
  const std::string where = "frame " + std::to_string(i);
  const FrameMeta& m = f.meta;
  requireFinite(m.stamp, where + " stamp");
  json j{{"file", f.file},
         {"robot", m.robot},
         {"stamp", m.stamp},
         {"odometry", pose(m.odometry, where + " odometry")},
         {"estimate", pose(m.estimate, where + " estimate")},
         {"covariance", matrix3(m.covariance, where + " covariance")},
         {"sensor_pose", isometry(m.sensorPose, where + " sensor_pose")},
         {"points", f.points},
         {"dropped_invalid", m.droppedInvalid}};
  if (m.truth) j["truth"] = pose(*m.truth, where + " truth");
  if (m.measurement)
    j["measurement"] = {{"pose", pose(m.measurement->pose, where + " measurement")},
                        {"covariance", matrix3(m.measurement->covariance, where + " measurement covariance")}};
  return j;
}

// ---- reading ----

class ManifestParser {
 public:
  explicit ManifestParser(const std::filesystem::path& file) : r_(file) {}

  SessionManifest parse() {
    const json doc = r_.parseFile();
    if (!doc.is_object()) r_.fail("(top level)", "must be an object (found " + std::string(doc.type_name()) + ")");
    SessionManifest m;
    const std::string format = r_.string(doc, "", "format");
    if (format != kSessionFormat) r_.fail("format", "is '" + format + "', expected '" + kSessionFormat + "'");
    const auto version = r_.integer(doc, "", "version", 1, std::numeric_limits<int>::max());
    if (version > kSessionVersion)
      r_.fail("version", "is " + std::to_string(version) + "; this GhostLab reads up to version " +
                             std::to_string(kSessionVersion));
    m.name = r_.string(doc, "", "name");
    const json& robots = r_.array(doc, "", "robots");
    if (robots.empty()) r_.fail("robots", "must list at least one robot");
    if (robots.size() > std::size_t(label::kMaxRobots))
      r_.fail("robots", "lists " + std::to_string(robots.size()) + " robots (at most " + std::to_string(label::kMaxRobots) + ")");
    for (std::size_t i = 0; i < robots.size(); ++i) m.robots.push_back(robot(robots[i], JsonReader::index("robots", i), i));
    if (r_.has(doc, "room")) m.room = room(r_.object(doc, "", "room"), "room");
    if (r_.has(doc, "up")) {
      const std::string up = r_.string(doc, "", "up");
      if (!parseUpConvention(up, m.up)) r_.fail("up", "is '" + up + "', expected " + upConventionNames());
    }
    if (r_.has(doc, "labels")) {
      const json& l = r_.object(doc, "", "labels");
      if (r_.has(l, "truth")) m.truthLabels = r_.string(l, "labels", "truth");
      if (r_.has(l, "hand")) m.handLabels = r_.string(l, "labels", "hand");
    }
    const json& frames = r_.array(doc, "", "frames");
    std::size_t total = 0;
    for (std::size_t i = 0; i < frames.size(); ++i) {
      m.frames.push_back(frame(frames[i], JsonReader::index("frames", i), m.robots.size()));
      total += m.frames.back().points;
    }
    m.points = std::size_t(r_.integer(doc, "", "points", 0, std::numeric_limits<std::int64_t>::max()));
    if (m.points != total)
      r_.fail("points", "is " + std::to_string(m.points) + " but the frames hold " + std::to_string(total));
    return m;
  }

 private:
  using Path = std::string;

  void requireObject(const json& j, const Path& path) {
    if (!j.is_object()) r_.fail(path, "must be an object (found " + std::string(j.type_name()) + ")");
  }
  float toFloat(double v, const Path& path) {
    if (!std::isfinite(v) || std::fabs(v) > double(std::numeric_limits<float>::max())) r_.fail(path, "is out of range");
    return float(v);
  }
  Eigen::Vector3f vec3f(const json& o, const Path& p, const char* key) {
    const auto v = r_.numbers(o, p, key, 3);
    const Path kp = JsonReader::join(p, key);
    return {toFloat(v[0], kp), toFloat(v[1], kp), toFloat(v[2], kp)};
  }
  Rgb8 rgb(const json& o, const Path& p, const char* key) {
    const auto v = r_.numbers(o, p, key, 3);
    Rgb8 c;
    std::uint8_t* ch[3] = {&c.r, &c.g, &c.b};
    for (int i = 0; i < 3; ++i) {
      if (v[std::size_t(i)] < 0 || v[std::size_t(i)] > 255 || v[std::size_t(i)] != std::floor(v[std::size_t(i)]))
        r_.fail(JsonReader::join(p, key), "must hold whole numbers 0..255");
      *ch[i] = std::uint8_t(v[std::size_t(i)]);
    }
    return c;
  }
  Rgb8 rgbAt(const json& a, const Path& p) {
    json wrap{{"c", a}};
    return rgb(wrap, p, "c");
  }
  Pose2 pose(const json& o, const Path& p, const char* key) {
    const json& j = r_.object(o, p, key);
    const Path kp = JsonReader::join(p, key);
    return {r_.number(j, kp, "x"), r_.number(j, kp, "y"), r_.number(j, kp, "theta")};
  }
  Eigen::Matrix3d matrix3(const json& o, const Path& p, const char* key) {
    const auto v = r_.numbers(o, p, key, 9);
    Eigen::Matrix3d m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m(r, c) = v[std::size_t(3 * r + c)];
    return m;
  }
  Eigen::Isometry3d isometry(const json& o, const Path& p, const char* key) {
    const json& j = r_.object(o, p, key);
    const Path kp = JsonReader::join(p, key);
    const auto t = r_.numbers(j, kp, "translation", 3);
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = matrix3(j, kp, "rotation");
    iso.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
    return iso;
  }

  Robot robot(const json& j, const Path& p, std::size_t i) {
    requireObject(j, p);
    Robot r;
    r.id = int(r_.integer(j, p, "id", 0, label::kMaxRobots - 1));
    if (std::size_t(r.id) != i) r_.fail(JsonReader::join(p, "id"), "is " + std::to_string(r.id) + ", expected " + std::to_string(i) + " (robots are listed in id order)");
    r.name = r_.string(j, p, "name");
    const std::string sensor = r_.string(j, p, "sensor");
    if (!parseSensorKind(sensor, r.sensor)) r_.fail(JsonReader::join(p, "sensor"), "is '" + sensor + "', not a known sensor kind");
    r.displayColour = rgb(j, p, "display_colour");
    r.mount = isometry(j, p, "mount");
    if (r_.has(j, "has_body")) {
      if (!j["has_body"].is_boolean()) r_.fail(JsonReader::join(p, "has_body"), "must be true or false");
      r.hasBody = j["has_body"].get<bool>();
    }
    const json& b = r_.object(j, p, "body");
    const Path bp = JsonReader::join(p, "body");
    r.body.size = vec3f(b, bp, "size");
    r.body.wheelClearance = toFloat(r_.number(b, bp, "wheel_clearance"), JsonReader::join(bp, "wheel_clearance"));
    r.body.mastSize = vec3f(b, bp, "mast_size");
    r.body.beaconRadius = toFloat(r_.number(b, bp, "beacon_radius"), JsonReader::join(bp, "beacon_radius"));
    r.body.beaconHeight = toFloat(r_.number(b, bp, "beacon_height"), JsonReader::join(bp, "beacon_height"));
    if (r_.has(b, "centre")) {
      const auto c = r_.numbers(b, bp, "centre", 2);
      const Path cp = JsonReader::join(bp, "centre");
      r.body.centre = {toFloat(c[0], cp), toFloat(c[1], cp)};
    }
    const json& cols = r_.array(b, bp, "colours", r.body.colours.size());
    for (std::size_t k = 0; k < cols.size(); ++k) r.body.colours[k] = rgbAt(cols[k], JsonReader::index(JsonReader::join(bp, "colours"), k));
    return r;
  }

  Room room(const json& j, const Path& p) {
    Room room;
    room.size = vec3f(j, p, "size");
    const json& obs = r_.array(j, p, "obstacles");
    for (std::size_t k = 0; k < obs.size(); ++k) {
      const Path op = JsonReader::index(JsonReader::join(p, "obstacles"), k);
      requireObject(obs[k], op);
      Obstacle o;
      o.name = r_.string(obs[k], op, "name");
      o.box = Eigen::AlignedBox3f(vec3f(obs[k], op, "min"), vec3f(obs[k], op, "max"));
      o.colour = rgb(obs[k], op, "colour");
      room.obstacles.push_back(o);
    }
    return room;
  }

  ManifestFrame frame(const json& j, const Path& p, std::size_t robots) {
    requireObject(j, p);
    ManifestFrame f;
    FrameMeta& m = f.meta;
    f.file = r_.string(j, p, "file");
    if (f.file.empty() || f.file.front() == '/' || f.file.find("..") != std::string::npos)
      r_.fail(JsonReader::join(p, "file"), "must be a relative path inside the session ('" + f.file + "')");
    m.robot = int(r_.integer(j, p, "robot", 0, std::int64_t(robots) - 1));
    m.stamp = r_.number(j, p, "stamp");
    m.odometry = pose(j, p, "odometry");
    m.estimate = pose(j, p, "estimate");
    m.covariance = matrix3(j, p, "covariance");
    m.sensorPose = isometry(j, p, "sensor_pose");
    f.points = std::size_t(r_.integer(j, p, "points", 0, std::numeric_limits<std::int64_t>::max()));
    m.droppedInvalid = std::size_t(r_.integer(j, p, "dropped_invalid", 0, std::numeric_limits<std::int64_t>::max()));
    if (r_.has(j, "truth")) m.truth = pose(j, p, "truth");
    if (r_.has(j, "measurement")) {
      const json& mj = r_.object(j, p, "measurement");
      const Path mp = JsonReader::join(p, "measurement");
      m.measurement = PoseMeasurement{pose(mj, mp, "pose"), matrix3(mj, mp, "covariance")};
    }
    return f;
  }

  JsonReader r_;
};

}  // namespace

std::string formatManifest(const SessionManifest& m) {
  json doc;
  doc["format"] = kSessionFormat;
  doc["version"] = kSessionVersion;
  doc["name"] = m.name;
  doc["points"] = m.points;
  json robots = json::array();
  for (const Robot& r : m.robots) robots.push_back(robotJson(r));
  doc["robots"] = robots;
  if (m.room) doc["room"] = roomJson(*m.room);
  if (m.up != UpConvention::ZUp) doc["up"] = toString(m.up);
  json labels = json::object();
  if (!m.truthLabels.empty()) labels["truth"] = m.truthLabels;
  if (!m.handLabels.empty()) labels["hand"] = m.handLabels;
  doc["labels"] = labels;
  json frames = json::array();
  for (std::size_t i = 0; i < m.frames.size(); ++i) frames.push_back(frameJson(m.frames[i], i));
  doc["frames"] = frames;
  return doc.dump(1) + "\n";
}

SessionManifest readManifest(const std::filesystem::path& file) { return ManifestParser(file).parse(); }

}  // namespace ghostlab::io
