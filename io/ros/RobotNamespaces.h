#pragma once
// The topic namespace each robot of a session is exported under (ROS 1 bags, ROS 2 logs):
// its name where that is a valid ROS name ([A-Za-z][A-Za-z0-9_]*) not used before, else
// robotI (then robotI_ while taken). Plain C++.
#include <string>
#include <vector>

#include "core/model/Session.h"

namespace ghostlab::io {

std::vector<std::string> robotNamespaces(const Session& session);

}  // namespace ghostlab::io
