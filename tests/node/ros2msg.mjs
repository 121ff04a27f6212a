// The ROS 2 (Humble/Jazzy) .msg definitions of the messages the tests write, in MCAP's
// ros2msg schema encoding: the type's own text, then each dependency after a line of 80 '='
// and "MSG: pkg/msg/Type".
const SEP = "=".repeat(80);
const defs = {
  "builtin_interfaces/msg/Time": "int32 sec\nuint32 nanosec\n",
  "std_msgs/msg/Header": "builtin_interfaces/Time stamp\nstring frame_id\n",
  "std_msgs/msg/String": "string data\n",
  "sensor_msgs/msg/PointField":
    "uint8 INT8    = 1\nuint8 UINT8   = 2\nuint8 INT16   = 3\nuint8 UINT16  = 4\nuint8 INT32   = 5\n" +
    "uint8 UINT32  = 6\nuint8 FLOAT32 = 7\nuint8 FLOAT64 = 8\nstring name\nuint32 offset\nuint8 datatype\nuint32 count\n",
  "sensor_msgs/msg/PointCloud2":
    "std_msgs/Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\n" +
    "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n",
  "sensor_msgs/msg/LaserScan":
    "std_msgs/Header header\nfloat32 angle_min\nfloat32 angle_max\nfloat32 angle_increment\n" +
    "float32 time_increment\nfloat32 scan_time\nfloat32 range_min\nfloat32 range_max\nfloat32[] ranges\nfloat32[] intensities\n",
  "geometry_msgs/msg/Point": "float64 x\nfloat64 y\nfloat64 z\n",
  "geometry_msgs/msg/Vector3": "float64 x\nfloat64 y\nfloat64 z\n",
  "geometry_msgs/msg/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1\n",
  "geometry_msgs/msg/Pose": "Point position\nQuaternion orientation\n",
  "geometry_msgs/msg/PoseWithCovariance": "Pose pose\nfloat64[36] covariance\n",
  "geometry_msgs/msg/Twist": "Vector3 linear\nVector3 angular\n",
  "geometry_msgs/msg/TwistWithCovariance": "Twist twist\nfloat64[36] covariance\n",
  "geometry_msgs/msg/PoseStamped": "std_msgs/Header header\nPose pose\n",
  "geometry_msgs/msg/PoseWithCovarianceStamped": "std_msgs/Header header\nPoseWithCovariance pose\n",
  "geometry_msgs/msg/Transform": "Vector3 translation\nQuaternion rotation\n",
  "geometry_msgs/msg/TransformStamped": "std_msgs/Header header\nstring child_frame_id\nTransform transform\n",
  "nav_msgs/msg/Odometry":
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n" +
    "geometry_msgs/TwistWithCovariance twist\n",
  "tf2_msgs/msg/TFMessage": "geometry_msgs/TransformStamped[] transforms\n",
};
const deps = {
  "std_msgs/msg/Header": ["builtin_interfaces/msg/Time"],
  "sensor_msgs/msg/PointCloud2": ["std_msgs/msg/Header", "sensor_msgs/msg/PointField"],
  "sensor_msgs/msg/LaserScan": ["std_msgs/msg/Header"],
  "geometry_msgs/msg/Pose": ["geometry_msgs/msg/Point", "geometry_msgs/msg/Quaternion"],
  "geometry_msgs/msg/PoseWithCovariance": ["geometry_msgs/msg/Pose"],
  "geometry_msgs/msg/Twist": ["geometry_msgs/msg/Vector3"],
  "geometry_msgs/msg/TwistWithCovariance": ["geometry_msgs/msg/Twist"],
  "geometry_msgs/msg/PoseStamped": ["std_msgs/msg/Header", "geometry_msgs/msg/Pose"],
  "geometry_msgs/msg/PoseWithCovarianceStamped": ["std_msgs/msg/Header", "geometry_msgs/msg/PoseWithCovariance"],
  "geometry_msgs/msg/Transform": ["geometry_msgs/msg/Vector3", "geometry_msgs/msg/Quaternion"],
  "geometry_msgs/msg/TransformStamped": ["std_msgs/msg/Header", "geometry_msgs/msg/Transform"],
  "nav_msgs/msg/Odometry": ["std_msgs/msg/Header", "geometry_msgs/msg/PoseWithCovariance", "geometry_msgs/msg/TwistWithCovariance"],
  "tf2_msgs/msg/TFMessage": ["geometry_msgs/msg/TransformStamped"],
};

function closure(type, seen = new Set()) {
  for (const d of deps[type] ?? []) {
    if (!seen.has(d)) {
      seen.add(d);
      closure(d, seen);
    }
  }
  return seen;
}

/** The ros2msg schema text of `type` ("sensor_msgs/msg/PointCloud2"). */
export function schemaText(type) {
  if (!(type in defs)) throw new Error(`no definition for ${type}`);
  let text = defs[type];
  for (const d of closure(type)) {
    if (d === type) continue;
    text += `${SEP}\nMSG: ${d.replace("/msg/", "/")}\n${defs[d]}`;
  }
  return text;
}
