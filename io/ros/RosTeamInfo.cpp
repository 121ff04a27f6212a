#include "io/ros/RosTeamInfo.h"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ghostlab::io {

namespace {
using nlohmann::json;

json vec3(const Eigen::Vector3f& v) { return json::array({v.x(), v.y(), v.z()}); }
Eigen::Vector3f toVec3(const json& j) { return {j.at(0).get<float>(), j.at(1).get<float>(), j.at(2).get<float>()}; }
json rgb(const Rgb8& c) { return json::array({c.r, c.g, c.b}); }
Rgb8 toRgb(const json& j) {
  return {j.at(0).get<std::uint8_t>(), j.at(1).get<std::uint8_t>(), j.at(2).get<std::uint8_t>()};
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
    j["robots"].push_back({{"name", r.name},
                           {"namespace", info.namespaces.at(i)},
                           {"sensor", toString(r.sensor)},
                           {"display_colour", rgb(r.displayColour)},
                           {"body", b}});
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
      if (r.contains("display_colour")) robot.displayColour = toRgb(r["display_colour"]);
      if (r.contains("body")) {
        const json& b = r["body"];
        robot.body.size = toVec3(b.at("size"));
        robot.body.wheelClearance = b.value("wheel_clearance", 0.0f);
        robot.body.mastSize = toVec3(b.at("mast_size"));
        robot.body.beaconRadius = b.value("beacon_radius", robot.body.beaconRadius);
        robot.body.beaconHeight = b.value("beacon_height", robot.body.beaconHeight);
        const json& cs = b.at("colours");
        for (std::size_t k = 0; k < robot.body.colours.size() && k < cs.size(); ++k)
          robot.body.colours[k] = toRgb(cs[k]);
      }
      info.namespaces.push_back(r.at("namespace").get<std::string>());
      info.robots.push_back(robot);
    }
    if (j.contains("room")) {
      Room room;
      room.size = toVec3(j["room"].at("size"));
      for (const json& o : j["room"].value("obstacles", json::array())) {
        Obstacle ob;
        ob.name = o.value("name", "");
        ob.box = Eigen::AlignedBox3f(toVec3(o.at("min")), toVec3(o.at("max")));
        if (o.contains("colour")) ob.colour = toRgb(o["colour"]);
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
