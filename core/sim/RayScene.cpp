#include "core/sim/RayScene.h"

#include <cmath>
#include <limits>

namespace ghostlab::sim {

namespace {

constexpr double kEps = 1e-9;

/// Entry of a ray into a box from outside: distance and the axis of the entry face.
bool enterBox(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::AlignedBox3d& b,
              double& tEnter, int& axis) {
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();
  int ax = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(d[i]) < 1e-15) {
      if (o[i] < b.min()[i] || o[i] > b.max()[i]) return false;
      continue;
    }
    const double inv = 1.0 / d[i];
    double ta = (b.min()[i] - o[i]) * inv, tb = (b.max()[i] - o[i]) * inv;
    if (ta > tb) std::swap(ta, tb);
    if (ta > t0) {
      t0 = ta;
      ax = i;
    }
    if (tb < t1) t1 = tb;
    if (t0 > t1) return false;
  }
  if (ax < 0 || t0 <= kEps) return false;  // origin inside the box, or box behind
  tEnter = t0;
  axis = ax;
  return true;
}

/// Entry of a ray into a vertical cylinder about the z axis (radius R, z0..z1) from outside:
/// distance, and 0 for the side or 1 for the top cap or -1 for the bottom cap.
bool enterCylinder(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double R, double z0, double z1,
                   double& tEnter, int& part) {
  const double hh = d.x() * d.x() + d.y() * d.y();
  const double c = o.x() * o.x() + o.y() * o.y() - R * R;
  if (hh > 1e-18) {
    const double b = o.x() * d.x() + o.y() * d.y();
    const double disc = b * b - hh * c;
    if (disc >= 0 && c > 0) {
      const double ts = (-b - std::sqrt(disc)) / hh;
      const double z = o.z() + ts * d.z();
      if (ts > kEps && z >= z0 && z <= z1) {
        tEnter = ts;
        part = 0;
        return true;
      }
    }
  }
  if (std::abs(d.z()) > 1e-15) {
    const bool fromAbove = d.z() < 0;
    if (fromAbove ? o.z() <= z1 : o.z() >= z0) return false;
    const double zc = fromAbove ? z1 : z0;
    const double tz = (zc - o.z()) / d.z();
    const double x = o.x() + tz * d.x(), y = o.y() + tz * d.y();
    if (tz > kEps && x * x + y * y <= R * R) {
      tEnter = tz;
      part = fromAbove ? 1 : -1;
      return true;
    }
  }
  return false;
}

/// Texture coordinates on a face perpendicular to `axis`.
void faceUv(const Eigen::Vector3d& p, int axis, float& u, float& v) {
  if (axis == 0) { u = float(p.y()); v = float(p.z()); }
  else if (axis == 1) { u = float(p.x()); v = float(p.z()); }
  else { u = float(p.x()); v = float(p.y()); }
}

}  // namespace

RobotPlacement RobotPlacement::of(const Pose2& p) {
  return {p.x, p.y, std::cos(p.theta), std::sin(p.theta)};
}

SurfaceLook beaconLook() {
  SurfaceLook l;
  l.colour = {235, 235, 225};
  l.colour2 = {150, 150, 140};
  l.texture = TextureKind::Speckle;
  l.cell = 0.02f;
  l.density = 0.5f;
  l.reflectance = 1.0f;
  return l;
}

RayScene::RayScene(const RoomSpec& room, const std::vector<RobotSpec>& robots)
    : size_(room.size.cast<double>()),
      walls_(room.walls),
      floor_(room.floor),
      ceiling_(room.ceiling),
      boxes_(obstacleBoxes(room)),
      beacon_(beaconLook()) {
  for (const RobotSpec& r : robots) {
    const RobotBody& b = r.body;
    RobotShape s;
    const Eigen::Vector3d half = 0.5 * b.size.cast<double>();
    s.body = Eigen::AlignedBox3d(Eigen::Vector3d(-half.x(), -half.y(), b.wheelClearance),
                                 Eigen::Vector3d(half.x(), half.y(), b.topOfBody()));
    const Eigen::Vector3d mh = 0.5 * b.mastSize.cast<double>();
    s.mast = Eigen::AlignedBox3d(Eigen::Vector3d(-mh.x(), -mh.y(), b.topOfBody()),
                                 Eigen::Vector3d(mh.x(), mh.y(), b.topOfMast()));
    s.beaconRadius = b.beaconRadius;
    s.beaconZ0 = b.topOfMast();
    s.beaconZ1 = b.topOfMast() + b.beaconHeight;
    s.reach = std::max({double(b.footprintRadius()), std::hypot(mh.x(), mh.y()), s.beaconRadius});
    // RobotBody colours: front (+x), back (-x), left (+y), right (-y), top (+z).
    const std::array<int, 6> colourOfFace{1, 0, 3, 2, 1, 4};
    for (int f = 0; f < 6; ++f) {
      SurfaceLook l = r.bodyLook;
      const Rgb8 c = b.colours[std::size_t(colourOfFace[std::size_t(f)])];
      l.colour = c;
      l.colour2 = Rgb8{std::uint8_t(c.r / 2), std::uint8_t(c.g / 2), std::uint8_t(c.b / 2)};
      s.faceLooks[std::size_t(f)] = l;
    }
    s.mastLook = r.bodyLook;
    s.cylinder = r.cylinderBody;
    s.bodyRadius = 0.5 * std::min(double(b.size.x()), double(b.size.y()));
    robots_.push_back(s);
  }
}

RayHit RayScene::cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double maxRange,
                      const RobotPlacement* placements, int self) const {
  RayHit best;
  double bestT = maxRange;

  // The room from inside: the nearest face the ray leaves through.
  {
    double tExit = std::numeric_limits<double>::infinity();
    int axis = -1, side = 0;
    for (int i = 0; i < 3; ++i) {
      if (d[i] > 1e-15) {
        const double t = (size_[i] - o[i]) / d[i];
        if (t < tExit) { tExit = t; axis = i; side = 1; }
      } else if (d[i] < -1e-15) {
        const double t = -o[i] / d[i];
        if (t < tExit) { tExit = t; axis = i; side = 0; }
      }
    }
    if (axis >= 0 && tExit > kEps && tExit <= bestT) {
      bestT = tExit;
      best.distance = tExit;
      best.normal = Eigen::Vector3d::Zero();
      best.normal[axis] = side ? -1.0 : 1.0;
      const Eigen::Vector3d p = o + tExit * d;
      faceUv(p, axis, best.u, best.v);
      if (axis == 2) {
        best.kind = side ? HitKind::Ceiling : HitKind::Floor;
        best.index = side ? 5 : 4;
        best.look = side ? &ceiling_ : &floor_;
      } else {
        best.kind = HitKind::Wall;
        best.index = 2 * axis + side;
        best.look = &walls_;
      }
      best.surfaceId = std::uint32_t(best.index);
    }
  }

  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    double t;
    int axis;
    if (enterBox(o, d, boxes_[i].box, t, axis) && t < bestT) {
      bestT = t;
      best.distance = t;
      best.kind = HitKind::Obstacle;
      best.index = int(i);
      best.normal = Eigen::Vector3d::Zero();
      best.normal[axis] = d[axis] > 0 ? -1.0 : 1.0;
      faceUv(o + t * d, axis, best.u, best.v);
      best.surfaceId = std::uint32_t(16 + 6 * i + 2 * std::size_t(axis) + (d[axis] > 0 ? 0 : 1));
      best.look = &boxes_[i].look;
    }
  }

  for (std::size_t r = 0; r < robots_.size(); ++r) {
    if (int(r) == self) continue;
    const RobotShape& s = robots_[r];
    const RobotPlacement& P = placements[r];
    // Ray in the robot frame: R^T (o - t), R^T d.
    const double ox = o.x() - P.x, oy = o.y() - P.y;
    const Eigen::Vector3d lo(P.c * ox + P.s * oy, -P.s * ox + P.c * oy, o.z());
    const Eigen::Vector3d ld(P.c * d.x() + P.s * d.y(), -P.s * d.x() + P.c * d.y(), d.z());
    // Quick reject: the ray's closest horizontal approach to the robot's axis.
    const double hh = ld.x() * ld.x() + ld.y() * ld.y();
    if (hh > 1e-18) {
      const double tc = std::max(0.0, -(lo.x() * ld.x() + lo.y() * ld.y()) / hh);
      const double cx = lo.x() + tc * ld.x(), cy = lo.y() + tc * ld.y();
      if (cx * cx + cy * cy > s.reach * s.reach) continue;
      if (tc - s.reach / std::sqrt(hh) > bestT) continue;  // enters beyond the best hit
    } else if (lo.x() * lo.x() + lo.y() * lo.y() > s.reach * s.reach) {
      continue;
    }
    auto take = [&](double t, HitKind kind, const Eigen::Vector3d& nLocal, float u, float v,
                    std::uint32_t sid, const SurfaceLook* look) {
      bestT = t;
      best.distance = t;
      best.kind = kind;
      best.index = int(r);
      best.normal = Eigen::Vector3d(P.c * nLocal.x() - P.s * nLocal.y(),
                                    P.s * nLocal.x() + P.c * nLocal.y(), nLocal.z());
      best.u = u;
      best.v = v;
      best.surfaceId = sid;
      best.look = look;
    };
    const std::uint32_t base = std::uint32_t(1000 + 16 * r);
    double t;
    int axis;
    int part;
    if (s.cylinder) {
      if (enterCylinder(lo, ld, s.bodyRadius, s.body.min().z(), s.body.max().z(), t, part) && t < bestT) {
        const Eigen::Vector3d p = lo + t * ld;
        Eigen::Vector3d n(0, 0, double(part));
        int face = part > 0 ? 5 : 4;
        float u = float(p.x()), v = float(p.y());
        if (part == 0) {
          n = Eigen::Vector3d(p.x(), p.y(), 0.0) / s.bodyRadius;
          // The side's colour by the quadrant it faces: front, back, left, right.
          face = std::abs(n.x()) >= std::abs(n.y()) ? (n.x() > 0 ? 1 : 0) : (n.y() > 0 ? 3 : 2);
          u = float(s.bodyRadius * std::atan2(p.y(), p.x()));
          v = float(p.z());
        }
        take(t, HitKind::Body, n, u, v, base + std::uint32_t(face), &s.faceLooks[std::size_t(face)]);
      }
    } else if (enterBox(lo, ld, s.body, t, axis) && t < bestT) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      const int side = ld[axis] > 0 ? 0 : 1;  // entering the min face (0) or the max face (1)
      n[axis] = side ? 1.0 : -1.0;
      float u, v;
      faceUv(lo + t * ld, axis, u, v);
      const int face = 2 * axis + side;
      take(t, HitKind::Body, n, u, v, base + std::uint32_t(face), &s.faceLooks[std::size_t(face)]);
    }
    if (s.mast.volume() > 0 && enterBox(lo, ld, s.mast, t, axis) && t < bestT) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = ld[axis] > 0 ? -1.0 : 1.0;
      float u, v;
      faceUv(lo + t * ld, axis, u, v);
      take(t, HitKind::Mast, n, u, v, base + 6 + std::uint32_t(axis), &s.mastLook);
    }
    // Beacon: vertical cylinder about the robot's z axis, with its two caps.
    if (s.beaconRadius > 0 && s.beaconZ1 > s.beaconZ0) {
      const double R = s.beaconRadius;
      if (hh > 1e-18) {
        const double b = lo.x() * ld.x() + lo.y() * ld.y();
        const double c = lo.x() * lo.x() + lo.y() * lo.y() - R * R;
        const double disc = b * b - hh * c;
        if (disc >= 0) {
          const double ts = (-b - std::sqrt(disc)) / hh;  // entering the side
          if (ts > kEps && ts < bestT) {
            const Eigen::Vector3d p = lo + ts * ld;
            if (p.z() >= s.beaconZ0 && p.z() <= s.beaconZ1) {
              const Eigen::Vector3d n(p.x() / R, p.y() / R, 0.0);
              take(ts, HitKind::Beacon, n, float(R * std::atan2(p.y(), p.x())), float(p.z()),
                   base + 10, &beacon_);
            }
          }
        }
      }
      if (std::abs(ld.z()) > 1e-15) {
        const double zc = ld.z() < 0 ? s.beaconZ1 : s.beaconZ0;  // the cap facing the ray
        const double tz = (zc - lo.z()) / ld.z();
        if (tz > kEps && tz < bestT) {
          const Eigen::Vector3d p = lo + tz * ld;
          if (p.x() * p.x() + p.y() * p.y() <= R * R)
            take(tz, HitKind::Beacon, Eigen::Vector3d(0, 0, ld.z() < 0 ? 1.0 : -1.0),
                 float(p.x()), float(p.y()), base + 11, &beacon_);
        }
      }
    }
  }
  return best;
}

}  // namespace ghostlab::sim
