#include "io/ros2/Ros2MessageSchemas.h"

#include <map>
#include <set>
#include <stdexcept>
#include <vector>

namespace ghostlab::io::ros2 {

namespace {

struct Definition {
  const char* text;
  std::vector<std::string> deps;
};

const std::map<std::string, Definition>& definitions() {
  static const std::map<std::string, Definition> d = {
      {"builtin_interfaces/msg/Time", {"int32 sec\nuint32 nanosec\n", {}}},
      {"std_msgs/msg/Header", {"builtin_interfaces/Time stamp\nstring frame_id\n", {"builtin_interfaces/msg/Time"}}},
      {"std_msgs/msg/String", {"string data\n", {}}},
      {"sensor_msgs/msg/PointField",
       {"uint8 INT8    = 1\nuint8 UINT8   = 2\nuint8 INT16   = 3\nuint8 UINT16  = 4\nuint8 INT32   = 5\n"
        "uint8 UINT32  = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\n\nstring name\nuint32 offset\nuint8 datatype\n"
        "uint32 count\n",
        {}}},
      {"sensor_msgs/msg/PointCloud2",
       {"std_msgs/Header header\n\nuint32 height\nuint32 width\n\nPointField[] fields\n\nbool    is_bigendian\n"
        "uint32  point_step\nuint32  row_step\nuint8[] data\n\nbool is_dense\n",
        {"std_msgs/msg/Header", "sensor_msgs/msg/PointField"}}},
      {"geometry_msgs/msg/Point", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/msg/Vector3", {"float64 x\nfloat64 y\nfloat64 z\n", {}}},
      {"geometry_msgs/msg/Quaternion", {"float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n", {}}},
      {"geometry_msgs/msg/Pose",
       {"Point position\nQuaternion orientation\n", {"geometry_msgs/msg/Point", "geometry_msgs/msg/Quaternion"}}},
      {"geometry_msgs/msg/PoseWithCovariance", {"Pose pose\nfloat64[36] covariance\n", {"geometry_msgs/msg/Pose"}}},
      {"geometry_msgs/msg/Twist", {"Vector3  linear\nVector3  angular\n", {"geometry_msgs/msg/Vector3"}}},
      {"geometry_msgs/msg/TwistWithCovariance", {"Twist twist\nfloat64[36] covariance\n", {"geometry_msgs/msg/Twist"}}},
      {"geometry_msgs/msg/PoseWithCovarianceStamped",
       {"std_msgs/Header header\nPoseWithCovariance pose\n",
        {"std_msgs/msg/Header", "geometry_msgs/msg/PoseWithCovariance"}}},
      {"geometry_msgs/msg/Transform",
       {"Vector3 translation\nQuaternion rotation\n", {"geometry_msgs/msg/Vector3", "geometry_msgs/msg/Quaternion"}}},
      {"geometry_msgs/msg/TransformStamped",
       {"std_msgs/Header header\nstring child_frame_id\nTransform transform\n",
        {"std_msgs/msg/Header", "geometry_msgs/msg/Transform"}}},
      {"nav_msgs/msg/Odometry",
       {"std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
        "geometry_msgs/TwistWithCovariance twist\n",
        {"std_msgs/msg/Header", "geometry_msgs/msg/PoseWithCovariance", "geometry_msgs/msg/TwistWithCovariance"}}},
      {"tf2_msgs/msg/TFMessage",
       {"geometry_msgs/TransformStamped[] transforms\n", {"geometry_msgs/msg/TransformStamped"}}},
  };
  return d;
}

void collect(const std::string& type, std::vector<std::string>& order, std::set<std::string>& seen) {
  for (const std::string& dep : definitions().at(type).deps) {
    if (!seen.insert(dep).second) continue;
    order.push_back(dep);
    collect(dep, order, seen);
  }
}

}  // namespace

std::string ros2msgSchema(const std::string& type) {
  const auto it = definitions().find(type);
  if (it == definitions().end()) throw std::invalid_argument("no ros2msg definition for " + type);
  std::string text = it->second.text;
  std::vector<std::string> deps;
  std::set<std::string> seen{type};
  collect(type, deps, seen);
  for (const std::string& d : deps) {
    const std::size_t slash = d.find("/msg/");
    text += std::string(80, '=') + "\nMSG: " + d.substr(0, slash) + "/" + d.substr(slash + 5) + "\n" +
            definitions().at(d).text;
  }
  return text;
}

}  // namespace ghostlab::io::ros2
