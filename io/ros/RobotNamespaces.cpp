#include "io/ros/RobotNamespaces.h"

#include <algorithm>
#include <cctype>
#include <set>

namespace ghostlab::io {

namespace {
bool validRosName(const std::string& s) {
  if (s.empty() || !std::isalpha((unsigned char)s[0])) return false;
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}
}  // namespace

std::vector<std::string> robotNamespaces(const Session& s) {
  std::vector<std::string> out;
  std::set<std::string> used;
  for (std::size_t i = 0; i < s.robots.size(); ++i) {
    std::string ns = s.robots[i].name;
    if (!validRosName(ns) || used.count(ns)) ns = "robot" + std::to_string(i);
    while (used.count(ns)) ns += "_";
    used.insert(ns);
    out.push_back(ns);
  }
  return out;
}

}  // namespace ghostlab::io
