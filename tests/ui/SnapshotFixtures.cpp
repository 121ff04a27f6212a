#include "tests/ui/SnapshotFixtures.h"

#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

namespace ghostlab::ui::snapshot {
namespace {

namespace fs = std::filesystem;

// Bump when a fixture changes, so an old folder in the build tree is not reused.
constexpr const char* kVersion = "v1";

struct Box {
  Eigen::Vector3d lo, hi;
};

/// Distance along the unit ray o + t d to where it leaves (inside = true) or enters the box.
std::optional<double> hitBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Box& b, bool inside) {
  double t0 = -1e30, t1 = 1e30;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (o[a] < b.lo[a] || o[a] > b.hi[a]) return std::nullopt;
      continue;
    }
    double u = (b.lo[a] - o[a]) / d[a], v = (b.hi[a] - o[a]) / d[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
  }
  if (t0 > t1) return std::nullopt;
  const double t = inside ? t1 : t0;
  return t > 1e-6 ? std::optional<double>(t) : std::nullopt;
}

std::optional<double> hitSphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r) {
  const Eigen::Vector3d oc = o - c;
  const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - r * r);
  if (disc < 0) return std::nullopt;
  const double t = -b - std::sqrt(disc);
  return t > 1e-6 ? std::optional<double>(t) : std::nullopt;
}

// --- depth camera (optical frame: x right, y down, z forward) --------------------------

void writeDepthCamera(const fs::path& file) {
  constexpr int W = 160, H = 120;
  constexpr double fx = 140, fy = 140, cx = 79.5, cy = 59.5, maxRange = 4.0;
  const double floorY = 0.8;                      // the floor 0.8 m below the camera
  const double leftX = -1.6, backZ = 3.6;         // a wall on the left, one ahead
  const Eigen::Vector3d ball(0.45, floorY - 0.35, 2.0);
  const Box crate{{-0.9, floorY - 0.5, 1.6}, {-0.35, floorY, 2.2}};
  pcl::PointCloud<pcl::PointXYZRGBA> cloud(W, H);
  cloud.is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const Eigen::Vector3d d = Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1).normalized();
      double best = 1e30;
      int what = -1;  // 0 floor, 1 left wall, 2 back wall, 3 ball, 4 crate
      auto take = [&](std::optional<double> t, int k) {
        if (t && *t < best) best = *t, what = k;
      };
      if (d.y() > 1e-9) take(floorY / d.y(), 0);
      if (d.x() < -1e-9) take(leftX / d.x(), 1);
      if (d.z() > 1e-9) {
        const double t = backZ / d.z();
        if ((t * d).y() > -1.4) take(t, 2);  // the back wall is 2.2 m high; above it, nothing
      }
      take(hitSphere(Eigen::Vector3d::Zero(), d, ball, 0.35), 3);
      take(hitBox(Eigen::Vector3d::Zero(), d, crate, false), 4);
      pcl::PointXYZRGBA& p = cloud.at(u, v);
      const Eigen::Vector3d q = best * d;
      if (what < 0 || best > maxRange || (what == 1 && q.y() < -1.4)) {  // no return: NaN, as drivers write it
        p.x = p.y = p.z = nan;
        p.r = p.g = p.b = 0;
        p.a = 255;
        continue;
      }
      p.x = float(q.x());
      p.y = float(q.y());
      p.z = float(q.z());
      std::uint8_t r = 0, g = 0, b = 0;
      if (what == 0) {
        const bool dark = (int(std::floor(q.x() / 0.5)) + int(std::floor(q.z() / 0.5))) % 2 != 0;
        r = dark ? 120 : 200, g = dark ? 90 : 170, b = dark ? 60 : 120;  // wooden tiles
      } else if (what == 1) {
        r = 150, g = 170, b = 200;
      } else if (what == 2) {
        const double shade = 0.75 + 0.25 * (q.y() + 1.4) / 2.2;
        r = std::uint8_t(210 * shade), g = std::uint8_t(210 * shade), b = std::uint8_t(225 * shade);
      } else if (what == 3) {
        r = 220, g = 40, b = 40;
      } else {
        r = 40, g = 170, b = 70;
      }
      p.r = r;
      p.g = g;
      p.b = b;
      p.a = 255;
    }
  cloud.sensor_origin_.setZero();
  cloud.sensor_orientation_.setIdentity();
  if (pcl::io::savePCDFileBinaryCompressed(file.string(), cloud) != 0)
    throw std::runtime_error(file.string() + ": PCL could not write it");
}

// --- a lone z-up PLY ---------------------------------------------------------------------

void writeLonePly(const fs::path& file) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  auto add = [&](double x, double y, double z) { cloud.push_back(pcl::PointXYZ(float(x), float(y), float(z))); };
  for (double x = 0; x <= 3.0; x += 0.03)
    for (double y = 0; y <= 2.5; y += 0.03) add(x, y, 0.002 * std::sin(7 * x + 3 * y));  // the floor
  for (double x = 0; x <= 3.0; x += 0.03)
    for (double z = 0; z <= 2.0; z += 0.03) add(x, 2.5, z);  // a wall behind
  for (double x = 1.0; x <= 2.0; x += 0.02)
    for (double y = 0.8; y <= 1.5; y += 0.02) add(x, y, 0.75);  // a table top
  for (double z = 0; z <= 0.75; z += 0.02)
    for (double cx : {1.02, 1.98})
      for (double cy : {0.82, 1.48}) add(cx, cy, z);  // its legs
  if (pcl::io::savePLYFileBinary(file.string(), cloud) != 0) throw std::runtime_error(file.string() + ": PCL could not write it");
}

// --- a one-sensor KTH DynamicMap folder ----------------------------------------------------

void writeKthOne(const fs::path& dir) {
  fs::create_directories(dir / "pcd");
  const Box room{{0, 0, 0}, {4, 4, 2.5}};
  const Box pillar{{2.6, 0.6, 0}, {3.0, 1.0, 2.5}};
  pcl::PointCloud<pcl::PointXYZI> gt;
  constexpr int kScans = 6, kRings = 16, kAzimuths = 240;
  for (int s = 0; s < kScans; ++s) {
    // The sensor drives along a gentle arc, 0.6 m up; a team-mate's box crosses ahead of it.
    const double t = double(s) / (kScans - 1);
    const Eigen::Vector3d at(0.8 + 2.0 * t, 2.6 - 0.8 * t * t, 0.6);
    const double heading = -0.5 * t;
    const Box mate{{1.9 + 0.3 * t, 1.6, 0}, {2.4 + 0.3 * t, 2.1, 0.45}};
    const Eigen::Quaterniond q(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
    pcl::PointCloud<pcl::PointXYZI> scan;
    for (int ring = 0; ring < kRings; ++ring) {
      const double el = (-15.0 + 30.0 * ring / (kRings - 1)) * M_PI / 180;
      for (int k = 0; k < kAzimuths; ++k) {
        const double az = 2 * M_PI * k / kAzimuths + heading;
        const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        double best = 1e30;
        bool dynamic = false, floorHit = false;
        if (auto h = hitBox(at, d, room, true)) best = *h, floorHit = (at + *h * d).z() < 1e-3;
        if (auto h = hitBox(at, d, pillar, false); h && *h < best) best = *h, floorHit = false;
        if (auto h = hitBox(at, d, mate, false); h && *h < best) best = *h, dynamic = true, floorHit = false;
        if (best > 1e29) continue;
        const Eigen::Vector3d p = at + best * d;
        pcl::PointXYZI pt;
        pt.x = float(p.x());
        pt.y = float(p.y());
        pt.z = float(p.z());
        pt.intensity = float(dynamic ? 80 : floorHit ? 20 : 40 + 10 * std::sin(3 * p.z()));
        scan.push_back(pt);
        pcl::PointXYZI g = pt;
        g.intensity = dynamic ? 1.0f : 0.0f;
        gt.push_back(g);
      }
    }
    scan.sensor_origin_ = Eigen::Vector4f(float(at.x()), float(at.y()), float(at.z()), 0);
    scan.sensor_orientation_ = q.cast<float>();
    char name[32];
    std::snprintf(name, sizeof name, "%06d.pcd", s);
    if (pcl::io::savePCDFileBinary((dir / "pcd" / name).string(), scan) != 0)
      throw std::runtime_error((dir / "pcd" / name).string() + ": PCL could not write it");
  }
  if (pcl::io::savePCDFileBinary((dir / "gt_cloud.pcd").string(), gt) != 0)
    throw std::runtime_error((dir / "gt_cloud.pcd").string() + ": PCL could not write it");
}

}  // namespace

fs::path snapshotFixtures(const fs::path& buildDir) {
  const fs::path dir = buildDir / (std::string("snapshot-fixtures-") + kVersion);
  if (fs::exists(dir / "done")) return dir;
  const fs::path tmp = buildDir / ("snapshot-fixtures-tmp-" + std::to_string(::getpid()));
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  writeDepthCamera(tmp / "depth-camera.pcd");
  writeLonePly(tmp / "lone.ply");
  writeKthOne(tmp / "kth-one");
  { std::FILE* f = std::fopen((tmp / "done").c_str(), "w"); if (f) std::fclose(f); }
  std::error_code ec;
  fs::rename(tmp, dir, ec);  // another process may have won the race: its copy is the same
  if (ec) fs::remove_all(tmp);
  if (!fs::exists(dir / "done")) throw std::runtime_error(dir.string() + ": could not write the snapshot fixtures");
  return dir;
}

}  // namespace ghostlab::ui::snapshot
