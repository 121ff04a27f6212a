#include "io/ros/RecordedLog.h"

namespace ghostlab::io {

std::string rosDatatype(const std::string& datatype) {
  const auto p = datatype.find("/msg/");
  return p == std::string::npos ? datatype : datatype.substr(0, p) + "/" + datatype.substr(p + 5);
}

}  // namespace ghostlab::io
