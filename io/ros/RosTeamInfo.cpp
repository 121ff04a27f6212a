#include "io/ros/RosTeamInfo.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "io/JsonReader.h"

namespace ghostlab::io {

namespace {
using nlohmann::json;

json vec3(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }
json rgb(const Rgb8& c) { return json::array({c.r, c.g, c.b}); }

// A length or a coordinate of the description, in metres. The bound keeps it a finite float
// (nlohmann's get<float> of 1e300 is out of a float's range) and is far beyond any room.
constexpr double kMaxMetres = 1e6;
float metres(const json& v, const std::string& what) {
  if (!v.is_number() || !(std::abs(v.get<double>()) <= kMaxMetres))
    throw std::runtime_error(what + " must be a number of metres of at most 1e6 (found " + v.dump() + ")");
  return float(v.get<double>());
}
float metresOr(const json& obj, const char* key, float fallback) {
  return obj.contains(key) ? metres(obj[key], std::string("'") + key + "'") : fallback;
}
Eigen::Vector3f toVec3(const json& j, const std::string& what) {
  if (!j.is_array() || j.size() != 3) throw std::runtime_error(what + " must be [x, y, z] (found " + j.dump() + ")");
  return {metres(j[0], what), metres(j[1], what), metres(j[2], what)};
}
// get<std::uint8_t> of -3.2 is undefined behaviour and of 300 wraps to 44: each channel must be
// a whole number 0..255.
Rgb8 toRgb(const json& j, const std::string& what) {
  const auto channel = [&](std::size_t i) {
    const auto c = j.is_array() && j.size() == 3 ? wholeNumberIn(j[i], 0, 255) : std::nullopt;
    if (!c) throw std::runtime_error(what + " must be [r, g, b] of 0..255 (found " + j.dump() + ")");
    return std::uint8_t(*c);
  };
  return {channel(0), channel(1), channel(2)};
}
}  // namespace

std::string encodeTeamInfo(const TeamInfo& info) {
  json j;
  j["format"] = "ghostlab-team";
  j["version"] = 1;
  j["name"] = info.name;
  j["stamp_origin"] = info.stampOrigin;
  j["robots"] = json::array();
  for (std::size_t i = 0; i < info.robots.size(); ++i) {
    const Robot& r = info.robots[i];
    json b;
    b["size"] = vec3(r.body.size);
    b["wheel_clearance"] = r.body.wheelClearance;
    b["mast_size"] = vec3(r.body.mastSize);
    b["beacon_radius"] = r.body.beaconRadius;
    b["beacon_height"] = r.body.beaconHeight;
    b["colours"] = json::array();
    for (const Rgb8& c : r.body.colours) b["colours"].push_back(rgb(c));
    // Where the box sits from the robot's pose: a robot whose pose is its sensor's (the KTH
    // layout) has its body off that pose. Left out when zero, as in a session's manifest.
    if (!r.body.centre.isZero()) b["centre"] = json::array({r.body.centre.x(), r.body.centre.y()});
    json robot = {{"name", r.name},
                  {"namespace", info.namespaces.at(i)},
                  {"sensor", toString(r.sensor)},
                  {"display_colour", rgb(r.displayColour)},
                  {"body", b}};
    if (!r.hasBody) robot["has_body"] = false;  // a lone sensor (a PCD, a folder of scans): no box to draw or filter
    j["robots"].push_back(robot);
  }
  if (info.room) {
    json room;
    room["size"] = vec3(info.room->size);
    room["obstacles"] = json::array();
    for (const Obstacle& o : info.room->obstacles)
      room["obstacles"].push_back(
          {{"name", o.name}, {"min", vec3(o.box.min())}, {"max", vec3(o.box.max())}, {"colour", rgb(o.colour)}});
    j["room"] = room;
  }
  return j.dump();
}

TeamInfo decodeTeamInfo(const std::string& text, const std::string& source) {
  TeamInfo info;
  try {
    const json j = json::parse(text);
    if (j.value("format", "") != "ghostlab-team") throw std::runtime_error("'format' is not ghostlab-team");
    info.name = j.value("name", "");
    info.stampOrigin = j.at("stamp_origin").get<double>();
    for (const json& r : j.at("robots")) {
      Robot robot;
      robot.id = int(info.robots.size());
      robot.name = r.at("name").get<std::string>();
      const std::string sensor = r.value("sensor", "unknown");
      if (!parseSensorKind(sensor, robot.sensor)) throw std::runtime_error("unknown sensor '" + sensor + "'");
      const std::string at = "robot '" + robot.name + "'";
      if (r.contains("display_colour")) robot.displayColour = toRgb(r["display_colour"], at + " display_colour");
      if (r.contains("body")) {
        const json& b = r["body"];
        robot.body.size = toVec3(b.at("size"), at + " body size");
        robot.body.wheelClearance = metresOr(b, "wheel_clearance", 0.0f);
        robot.body.mastSize = toVec3(b.at("mast_size"), at + " body mast_size");
        robot.body.beaconRadius = metresOr(b, "beacon_radius", robot.body.beaconRadius);
        robot.body.beaconHeight = metresOr(b, "beacon_height", robot.body.beaconHeight);
        if (b.contains("centre")) {
          const json& c = b["centre"];
          if (!c.is_array() || c.size() != 2)
            throw std::runtime_error(at + " body centre must be [x, y] (found " + c.dump() + ")");
          robot.body.centre = {metres(c[0], at + " body centre"), metres(c[1], at + " body centre")};
        }
        const json& cs = b.at("colours");
        for (std::size_t k = 0; k < robot.body.colours.size() && k < cs.size(); ++k)
          robot.body.colours[k] = toRgb(cs[k], at + " body colour");
      }
      if (r.contains("has_body")) {
        if (!r["has_body"].is_boolean())
          throw std::runtime_error(at + " has_body must be true or false (found " + r["has_body"].dump() + ")");
        robot.hasBody = r["has_body"].get<bool>();
      }
      info.namespaces.push_back(r.at("namespace").get<std::string>());
      info.robots.push_back(robot);
    }
    if (j.contains("room")) {
      Room room;
      room.size = toVec3(j["room"].at("size"), "room size");
      for (const json& o : j["room"].value("obstacles", json::array())) {
        Obstacle ob;
        ob.name = o.value("name", "");
        const std::string at = "obstacle '" + ob.name + "'";
        ob.box = Eigen::AlignedBox3f(toVec3(o.at("min"), at + " min"), toVec3(o.at("max"), at + " max"));
        if (o.contains("colour")) ob.colour = toRgb(o["colour"], at + " colour");
        room.obstacles.push_back(ob);
      }
      info.room = room;
    }
  } catch (const std::exception& e) {
    throw std::runtime_error(source + ": bad /ghostlab/session team description: " + e.what());
  }
  return info;
}

}  // namespace ghostlab::io
