#include "io/ros2/CdrMessages.h"

#include <array>

#include "io/ros2/CdrReader.h"

namespace ghostlab::io::ros2 {

namespace {

LogHeader readHeader(CdrReader& r) {
  LogHeader h;
  const std::int32_t sec = r.i32();
  const std::uint32_t nsec = r.u32();
  h.stamp = double(sec) + double(nsec) * 1e-9;
  h.frameId = r.string();
  return h;
}

struct PoseFields {
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
};

PoseFields readPose(CdrReader& r) {
  PoseFields p;
  const double px = r.f64(), py = r.f64(), pz = r.f64();
  const double qx = r.f64(), qy = r.f64(), qz = r.f64(), qw = r.f64();
  p.position = {px, py, pz};
  p.orientation = Eigen::Quaterniond(qw, qx, qy, qz);
  return p;
}

Eigen::Quaterniond normalised(Eigen::Quaterniond q) {
  if (q.squaredNorm() < 1e-12) return Eigen::Quaterniond::Identity();
  q.normalize();
  return q;
}

StampedPose stampedPose(double stamp, const PoseFields& p, const std::array<double, 36>* cov) {
  StampedPose s;
  s.stamp = stamp;
  s.translation = p.position;
  s.rotation = normalised(p.orientation);
  if (cov) {
    // ROS 6x6 covariance order (x, y, z, roll, pitch, yaw): keep the planar x, y, yaw block.
    const int idx[3] = {0, 1, 5};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) s.covariance(a, b) = (*cov)[std::size_t(6 * idx[a] + idx[b])];
  }
  return s;
}

std::array<double, 36> readCovariance(CdrReader& r) {
  std::array<double, 36> c{};
  for (double& v : c) v = r.f64();
  return c;
}

void readPointCloud2(CdrReader& r, LogMessage& out) {
  out.header = readHeader(r);
  CloudView& v = out.cloud;
  v = CloudView{};
  v.height = r.u32();
  v.width = r.u32();
  // Each PointField takes at least 4 (name length) + 4 (offset) + 1 + 4 (count) bytes.
  const std::uint32_t nFields = r.sequenceLength(13);
  v.fields.resize(nFields);
  for (CloudField& f : v.fields) {
    f.name = r.string();
    f.offset = r.u32();
    f.datatype = r.u8();
    f.count = r.u32();
  }
  v.bigEndian = r.boolean();
  v.pointStep = r.u32();
  v.rowStep = r.u32();
  const std::uint32_t n = r.sequenceLength(1);
  v.data = r.bytes(n);
  v.dataSize = n;
  r.boolean();  // is_dense
}

void readFloats(CdrReader& r, std::vector<float>& out) {
  const std::uint32_t n = r.sequenceLength(4);
  out.resize(n);
  for (float& f : out) f = r.f32();
}

void readLaserScan(CdrReader& r, LogMessage& out) {
  out.header = readHeader(r);
  LaserScanData& s = out.scan;
  s.angleMin = r.f32();
  s.angleMax = r.f32();
  s.angleIncrement = r.f32();
  s.timeIncrement = r.f32();
  s.scanTime = r.f32();
  s.rangeMin = r.f32();
  s.rangeMax = r.f32();
  readFloats(r, s.ranges);
  readFloats(r, s.intensities);
}

void readOdometry(CdrReader& r, LogMessage& out) {
  out.header = readHeader(r);
  out.childFrame = r.string();
  const PoseFields p = readPose(r);
  const std::array<double, 36> cov = readCovariance(r);
  // twist (TwistWithCovariance): 6 + 36 float64, read so a short message is refused.
  for (int i = 0; i < 42; ++i) r.f64();
  out.pose = stampedPose(out.header.stamp, p, &cov);
}

void readPoseWithCovarianceStamped(CdrReader& r, LogMessage& out) {
  out.header = readHeader(r);
  const PoseFields p = readPose(r);
  const std::array<double, 36> cov = readCovariance(r);
  out.pose = stampedPose(out.header.stamp, p, &cov);
}

void readPoseStamped(CdrReader& r, LogMessage& out) {
  out.header = readHeader(r);
  out.pose = stampedPose(out.header.stamp, readPose(r), nullptr);
}

void readTransforms(CdrReader& r, LogMessage& out) {
  // A TransformStamped takes at least 4 + 4 + 4 + 4 (stamp, two empty strings) + 56 bytes.
  const std::uint32_t n = r.sequenceLength(72);
  out.transforms.clear();
  out.transforms.reserve(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    LogTransform t;
    const LogHeader h = readHeader(r);
    t.parent = h.frameId;
    t.stamp = h.stamp;
    t.child = r.string();
    const double tx = r.f64(), ty = r.f64(), tz = r.f64();
    const double qx = r.f64(), qy = r.f64(), qz = r.f64(), qw = r.f64();
    t.parentFromChild = Eigen::Isometry3d::Identity();
    t.parentFromChild.linear() = normalised(Eigen::Quaterniond(qw, qx, qy, qz)).toRotationMatrix();
    t.parentFromChild.translation() = Eigen::Vector3d(tx, ty, tz);
    out.transforms.push_back(std::move(t));
  }
}

}  // namespace

LogMessageKind kindOfDatatype(const std::string& t) {
  if (t == "sensor_msgs/PointCloud2") return LogMessageKind::PointCloud2;
  if (t == "sensor_msgs/LaserScan") return LogMessageKind::LaserScan;
  if (t == "nav_msgs/Odometry") return LogMessageKind::Odometry;
  if (t == "geometry_msgs/PoseWithCovarianceStamped") return LogMessageKind::PoseWithCovarianceStamped;
  if (t == "geometry_msgs/PoseStamped") return LogMessageKind::PoseStamped;
  if (t == "tf2_msgs/TFMessage") return LogMessageKind::Transforms;
  if (t == "std_msgs/String") return LogMessageKind::String;
  return LogMessageKind::Other;
}

void decodeCdrMessage(const std::uint8_t* data, std::size_t size, LogMessage& out) {
  out.kind = kindOfDatatype(out.datatype);
  out.header = LogHeader{};
  if (out.kind == LogMessageKind::Other) return;
  CdrReader r(data, size);
  switch (out.kind) {
    case LogMessageKind::PointCloud2: readPointCloud2(r, out); break;
    case LogMessageKind::LaserScan: readLaserScan(r, out); break;
    case LogMessageKind::Odometry: readOdometry(r, out); break;
    case LogMessageKind::PoseWithCovarianceStamped: readPoseWithCovarianceStamped(r, out); break;
    case LogMessageKind::PoseStamped: readPoseStamped(r, out); break;
    case LogMessageKind::Transforms: readTransforms(r, out); break;
    case LogMessageKind::String: out.text = r.string(); break;
    case LogMessageKind::Other: break;
  }
}

}  // namespace ghostlab::io::ros2
