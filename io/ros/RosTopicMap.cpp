#include "io/ros/RosTopicMap.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace ghostlab::io {

namespace {

bool naturalLess(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit((unsigned char)a[i]) && std::isdigit((unsigned char)b[j])) {
      std::size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit((unsigned char)a[i2])) ++i2;
      while (j2 < b.size() && std::isdigit((unsigned char)b[j2])) ++j2;
      const std::string na = a.substr(i, i2 - i), nb = b.substr(j, j2 - j);
      const unsigned long long va = std::stoull(na), vb = std::stoull(nb);
      if (va != vb) return va < vb;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

std::string leafOf(const std::string& topic) {
  const auto p = topic.find_last_of('/');
  return p == std::string::npos ? topic : topic.substr(p + 1);
}

bool isCloudType(const std::string& t) {
  return t == "sensor_msgs/PointCloud2" || t == "sensor_msgs/LaserScan" || t == "sensor_msgs/MultiEchoLaserScan";
}
bool isOdomType(const std::string& t) { return t == "nav_msgs/Odometry"; }
bool isPoseType(const std::string& t) {
  return t == "geometry_msgs/PoseWithCovarianceStamped" || t == "geometry_msgs/PoseStamped";
}

std::string robotNameFor(const std::string& ns, const std::string& cloudTopic) {
  if (!ns.empty()) return ns;
  std::string leaf = leafOf(cloudTopic);
  return leaf.empty() ? "robot" : leaf;
}

RobotTopics* robotByName(std::vector<RobotTopics>& rs, const std::string& name) {
  for (auto& r : rs)
    if (r.name == name) return &r;
  return nullptr;
}

void attachPoseTopics(std::vector<RobotTopics>& robots, const std::vector<TopicInfo>& topics) {
  // Attach odometry/pose/truth topics to the robot of the same namespace (first found, in
  // sorted topic order, so the result does not depend on the listing order).
  std::vector<TopicInfo> sorted = topics;
  std::sort(sorted.begin(), sorted.end(), [](const TopicInfo& a, const TopicInfo& b) { return a.topic < b.topic; });
  for (const TopicInfo& t : sorted) {
    const std::string ns = topicNamespace(t.topic);
    if (ns.empty()) continue;
    RobotTopics* r = robotByName(robots, ns);
    if (!r) continue;
    std::string leaf = leafOf(t.topic);
    std::transform(leaf.begin(), leaf.end(), leaf.begin(), [](unsigned char c) { return std::tolower(c); });
    if (isOdomType(t.datatype)) {
      if (leaf.find("truth") != std::string::npos) {
        if (r->truth.empty()) r->truth = t.topic;
      } else if (r->odom.empty()) {
        r->odom = t.topic;
      }
    } else if (isPoseType(t.datatype) && r->pose.empty()) {
      r->pose = t.topic;
    } else if (t.datatype == "std_msgs/String" && leaf == "robot_description" && r->description.empty()) {
      r->description = t.topic;
    }
  }
}

}  // namespace

std::string topicNamespace(const std::string& topic) {
  std::string t = topic;
  if (!t.empty() && t.front() == '/') t.erase(0, 1);
  const auto p = t.find('/');
  return p == std::string::npos ? std::string() : t.substr(0, p);
}

TopicRole RosTopicMap::roleOf(const std::string& topic, int& robot) const {
  robot = -1;
  if (topic == tfTopic) return TopicRole::Tf;
  if (topic == tfStaticTopic) return TopicRole::TfStatic;
  if (topic == teamTopic) return TopicRole::Team;
  if (topic == descriptionTopic) return TopicRole::Description;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotTopics& r = robots[i];
    robot = int(i);
    if (std::find(r.clouds.begin(), r.clouds.end(), topic) != r.clouds.end()) return TopicRole::Cloud;
    if (topic == r.odom) return TopicRole::Odometry;
    if (topic == r.pose) return TopicRole::Pose;
    if (topic == r.truth) return TopicRole::Truth;
    if (topic == r.description) return TopicRole::Description;
  }
  robot = -1;
  return TopicRole::Ignored;
}

std::size_t RosTopicMap::extend(const std::vector<TopicInfo>& topics) {
  std::vector<TopicInfo> clouds;
  for (const TopicInfo& t : topics)
    if (isCloudType(t.datatype)) clouds.push_back(t);
  std::sort(clouds.begin(), clouds.end(),
            [](const TopicInfo& a, const TopicInfo& b) { return naturalLess(a.topic, b.topic); });
  std::vector<RobotTopics> fresh;
  for (const TopicInfo& c : clouds) {
    int dummy;
    // A topic has one role: one already a robot's cloud, or the tf, team or description
    // topic that a corrupt log gives a cloud's type, makes no robot.
    if (roleOf(c.topic, dummy) != TopicRole::Ignored) continue;
    const std::string name = robotNameFor(topicNamespace(c.topic), c.topic);
    if (RobotTopics* r = robotByName(robots, name)) {
      r->clouds.push_back(c.topic);
      continue;
    }
    if (RobotTopics* r = robotByName(fresh, name)) {
      r->clouds.push_back(c.topic);
      continue;
    }
    RobotTopics r;
    r.name = name;
    r.clouds.push_back(c.topic);
    fresh.push_back(r);
  }
  std::sort(fresh.begin(), fresh.end(),
            [](const RobotTopics& a, const RobotTopics& b) { return naturalLess(a.name, b.name); });
  const std::size_t added = fresh.size();
  for (auto& r : fresh) robots.push_back(std::move(r));
  attachPoseTopics(robots, topics);
  return added;
}

RosTopicMap RosTopicMap::discover(const std::vector<TopicInfo>& topics) {
  RosTopicMap m;
  m.extend(topics);
  return m;
}

RosTopicMap RosTopicMap::make(const RosConfig& config, const std::vector<TopicInfo>& topics) {
  if (config.robots.empty()) return discover(topics);
  RosTopicMap m;
  m.robots = config.robots;
  return m;
}

std::vector<std::string> RosTopicMap::subscribedTopics() const {
  std::vector<std::string> out{tfTopic, tfStaticTopic, teamTopic, descriptionTopic};
  for (const RobotTopics& r : robots) {
    out.insert(out.end(), r.clouds.begin(), r.clouds.end());
    for (const std::string* t : {&r.odom, &r.pose, &r.truth, &r.description})
      if (!t->empty()) out.push_back(*t);
  }
  return out;
}

RosConfig parseRosConfig(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(source + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw std::runtime_error(source + ": the top level must be an object");
  RosConfig c;
  auto number = [&](const char* key, double& out) {
    if (!j.contains(key)) return;
    if (!j[key].is_number() || j[key].get<double>() < 0)
      throw std::runtime_error(source + ": '" + key + "' must be a non-negative number of seconds");
    out = j[key].get<double>();
  };
  number("reorder_window", c.reorderWindow);
  number("stale_after", c.staleAfter);
  if (j.contains("robots")) {
    if (!j["robots"].is_array()) throw std::runtime_error(source + ": 'robots' must be an array");
    for (std::size_t i = 0; i < j["robots"].size(); ++i) {
      const auto& r = j["robots"][i];
      const std::string where = source + ": robots[" + std::to_string(i) + "]";
      if (!r.is_object()) throw std::runtime_error(where + " must be an object");
      RobotTopics t;
      auto str = [&](const char* key, std::string& out) {
        if (!r.contains(key)) return;
        if (!r[key].is_string()) throw std::runtime_error(where + "." + key + " must be a string");
        out = r[key].get<std::string>();
      };
      str("name", t.name);
      if (t.name.empty()) throw std::runtime_error(where + ".name is missing");
      if (!r.contains("points")) throw std::runtime_error(where + ".points is missing");
      if (r["points"].is_string()) {
        t.clouds.push_back(r["points"].get<std::string>());
      } else if (r["points"].is_array()) {
        for (const auto& p : r["points"]) {
          if (!p.is_string()) throw std::runtime_error(where + ".points must hold topic names");
          t.clouds.push_back(p.get<std::string>());
        }
      } else {
        throw std::runtime_error(where + ".points must be a topic name or a list of them");
      }
      str("odom", t.odom);
      str("pose", t.pose);
      str("truth", t.truth);
      str("body_frame", t.bodyFrame);
      str("description", t.description);
      if (r.contains("body")) {
        const auto& b = r["body"];
        const std::string bw = where + ".body";
        if (!b.is_object()) throw std::runtime_error(bw + " must be an object");
        RobotBody body;
        if (!b.contains("size") || !b["size"].is_array() || b["size"].size() != 3)
          throw std::runtime_error(bw + ".size must be [length, width, height] in metres");
        // Metres, up to a kilometre: no robot is larger, and a size like 1e300 became an
        // infinite float box.
        constexpr double kMaxMetres = 1000;
        for (int k = 0; k < 3; ++k) {
          if (!b["size"][k].is_number() || !(b["size"][k].get<double>() > 0 && b["size"][k].get<double>() <= kMaxMetres))
            throw std::runtime_error(bw + ".size must hold three positive numbers of metres (at most 1000)");
          body.size[k] = float(b["size"][k].get<double>());
        }
        if (b.contains("wheel_clearance")) {
          const auto& w = b["wheel_clearance"];
          if (!w.is_number() || !(w.get<double>() >= 0 && w.get<double>() <= kMaxMetres))
            throw std::runtime_error(bw + ".wheel_clearance must be a non-negative number of metres (at most 1000)");
          body.wheelClearance = float(w.get<double>());
        }
        body.mastSize = Eigen::Vector3f::Zero();  // the box given is the whole robot
        body.beaconRadius = body.beaconHeight = 0;
        t.body = body;
      }
      std::string sensor;
      str("sensor", sensor);
      if (!sensor.empty() && !parseSensorKind(sensor, t.sensor))
        throw std::runtime_error(where + ".sensor: unknown sensor kind '" + sensor + "'");
      c.robots.push_back(std::move(t));
    }
  }
  return c;
}

RosConfig readRosConfig(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the ROS config file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parseRosConfig(ss.str(), path);
}

}  // namespace ghostlab::io
