#include "core/sim/ScenarioFamily.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/sim/SeedStreams.h"
#include "core/sim/TrackPath.h"

namespace ghostlab::sim {

namespace {

/// Uniform draws with a mapping of our own (std::uniform_real_distribution's output is
/// left to the library).
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(mix64(seed ^ 0xFA311Cull)) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * double(rng_() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) { return lo + int(rng_() % std::uint64_t(hi - lo + 1)); }  // inclusive
  bool chance(double p) { return uniform(0, 1) < p; }
  template <class T>
  const T& pick(const std::vector<T>& v) { return v[std::size_t(integer(0, int(v.size()) - 1))]; }

 private:
  std::mt19937_64 rng_;
};

using Rect = Eigen::AlignedBox2d;

Rgb8 randomColour(Draw& d, int lo = 60, int hi = 230) {
  return Rgb8{std::uint8_t(d.integer(lo, hi)), std::uint8_t(d.integer(lo, hi)), std::uint8_t(d.integer(lo, hi))};
}

SurfaceLook randomLook(Draw& d, float reflLo, float reflHi) {
  SurfaceLook l;
  l.colour = randomColour(d, 90, 235);
  l.colour2 = Rgb8{std::uint8_t(l.colour.r * 3 / 5), std::uint8_t(l.colour.g * 3 / 5), std::uint8_t(l.colour.b * 3 / 5)};
  l.texture = d.chance(0.2) ? TextureKind::Checker : TextureKind::Speckle;
  l.cell = float(d.uniform(0.03, 0.08));
  l.density = float(d.uniform(0.25, 0.6));
  l.reflectance = float(d.uniform(reflLo, reflHi));
  return l;
}

/// The floor a robot may drive on: free rectangles minus clutter.
struct FreeFloor {
  std::vector<Rect> rooms;      // union of free rectangles
  std::vector<Rect> clutter;    // footprints of the clutter
  std::vector<Eigen::Vector2d> doors;  // corridor ends, to route robots through

  bool freeAt(const Eigen::Vector2d& p, double margin) const {
    bool inside = false;
    for (const Rect& r : rooms)
      if (p.x() >= r.min().x() + margin && p.x() <= r.max().x() - margin && p.y() >= r.min().y() + margin &&
          p.y() <= r.max().y() - margin) {
        inside = true;
        break;
      }
    if (!inside) return false;
    for (const Rect& c : clutter)
      if (p.x() > c.min().x() - margin && p.x() < c.max().x() + margin && p.y() > c.min().y() - margin &&
          p.y() < c.max().y() + margin)
        return false;
    return true;
  }
  bool freeSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double margin) const {
    const int n = std::max(1, int(std::ceil((b - a).norm() / 0.05)));
    for (int i = 0; i <= n; ++i)
      if (!freeAt(a + (b - a) * (double(i) / n), margin)) return false;
    return true;
  }
  Eigen::Vector2d randomPoint(Draw& d, double margin) const {
    for (int tries = 0; tries < 400; ++tries) {
      const Rect& r = rooms[std::size_t(d.integer(0, int(rooms.size()) - 1))];
      // Drawn in sequence, y first: two draws as one call's arguments were evaluated in an
      // order the compiler chose (GCC: y first, clang: x first), so a family seed drew a
      // different team per compiler (found by the clang build's suite). y first keeps every
      // seed's team as tuned and reported.
      const double py = d.uniform(r.min().y(), r.max().y());
      const double px = d.uniform(r.min().x(), r.max().x());
      const Eigen::Vector2d p(px, py);
      if (freeAt(p, margin)) return p;
    }
    return rooms[0].center();
  }
};

ObstacleSpec block(const std::string& name, Eigen::Vector3f lo, Eigen::Vector3f hi, const SurfaceLook& look) {
  ObstacleSpec o;
  o.name = name;
  o.box = Eigen::AlignedBox3f(lo, hi);
  o.look = look;
  return o;
}

std::string fmt(const char* f, double a = 0, double b = 0, double c = 0, double e = 0) {
  char buf[200];
  std::snprintf(buf, sizeof buf, f, a, b, c, e);
  return buf;
}

/// Room shape and walls; returns the free floor (before clutter).
FreeFloor drawRoom(Draw& d, RoomSpec& room, std::string& what) {
  FreeFloor floor;
  room.obstacles.clear();
  room.walls = randomLook(d, 0.3f, 0.7f);
  room.floor = randomLook(d, 0.2f, 0.5f);
  room.ceiling = randomLook(d, 0.4f, 0.8f);
  const float h = float(d.uniform(2.6, 3.6));
  const int shape = d.integer(0, 2);
  if (shape == 0) {
    const double w = d.uniform(4.0, 8.0), l = d.uniform(4.0, 8.0);
    room.size = {float(w), float(l), h};
    floor.rooms.push_back(Rect(Eigen::Vector2d(0, 0), Eigen::Vector2d(w, l)));
    what = fmt("rectangle %.1f x %.1f m, ceiling %.1f m", w, l, h);
  } else if (shape == 1) {
    const double w = d.uniform(5.0, 8.0), l = d.uniform(5.0, 8.0);
    const double a = d.uniform(0.35, 0.55) * w, b = d.uniform(0.35, 0.55) * l;
    room.size = {float(w), float(l), h};
    // One corner walled off (a full-height block in the walls' look).
    const int corner = d.integer(0, 3);
    const double x0 = (corner & 1) ? w - a : 0.0, y0 = (corner & 2) ? l - b : 0.0;
    room.obstacles.push_back(block("wall", {float(x0), float(y0), 0.0f}, {float(x0 + a), float(y0 + b), h}, room.walls));
    // Free: the two strips beside the block.
    const double sx0 = (corner & 1) ? 0.0 : a, sx1 = (corner & 1) ? w - a : w;
    const double sy0 = (corner & 2) ? 0.0 : b, sy1 = (corner & 2) ? l - b : l;
    floor.rooms.push_back(Rect(Eigen::Vector2d(sx0, 0), Eigen::Vector2d(sx1, l)));
    floor.rooms.push_back(Rect(Eigen::Vector2d(0, sy0), Eigen::Vector2d(w, sy1)));
    what = fmt("L-shape %.1f x %.1f m less a %.1f x %.1f m corner", w, l, a, b) + fmt(", ceiling %.1f m", h);
  } else {
    const double w1 = d.uniform(3.0, 4.5), w2 = d.uniform(3.0, 4.5), c = d.uniform(1.5, 3.0);
    const double l = d.uniform(4.0, 6.5), cw = d.uniform(1.2, 1.8);
    const double y0 = d.uniform(0.5, l - cw - 0.5);
    const double w = w1 + c + w2;
    room.size = {float(w), float(l), h};
    room.obstacles.push_back(block("wall", {float(w1), 0.0f, 0.0f}, {float(w1 + c), float(y0), h}, room.walls));
    room.obstacles.push_back(block("wall", {float(w1), float(y0 + cw), 0.0f}, {float(w1 + c), float(l), h}, room.walls));
    floor.rooms.push_back(Rect(Eigen::Vector2d(0, 0), Eigen::Vector2d(w1, l)));
    floor.rooms.push_back(Rect(Eigen::Vector2d(w1 + c, 0), Eigen::Vector2d(w, l)));
    floor.rooms.push_back(Rect(Eigen::Vector2d(w1 - 0.6, y0), Eigen::Vector2d(w1 + c + 0.6, y0 + cw)));
    floor.doors = {Eigen::Vector2d(w1 - 0.6, y0 + 0.5 * cw), Eigen::Vector2d(w1 + c + 0.6, y0 + 0.5 * cw)};
    what = fmt("two rooms %.1f and %.1f m wide, %.1f m deep, joined by a corridor %.1f m wide", w1, w2, l, cw) +
           fmt(" and %.1f m long, ceiling %.1f m", c, h);
  }
  return floor;
}

void drawClutter(Draw& d, RoomSpec& room, FreeFloor& floor, std::string& what) {
  const int n = d.integer(2, 6);
  int placed = 0;
  for (int i = 0; i < n; ++i) {
    const int kind = d.integer(0, 2);  // box, table, pillar
    const double sx = kind == 2 ? d.uniform(0.2, 0.4) : d.uniform(0.3, 1.0);
    const double sy = kind == 2 ? sx : d.uniform(0.3, 1.0);
    const double sz = kind == 2 ? room.size.z() : (kind == 1 ? d.uniform(0.6, 0.8) : d.uniform(0.25, 0.9));
    // Along a wall: a free point near the floor's edge, keeping a 1.2 m lane.
    for (int tries = 0; tries < 60; ++tries) {
      const Eigen::Vector2d p = floor.randomPoint(d, 0.05);
      const Rect r(p, p + Eigen::Vector2d(sx, sy));
      if (!floor.freeAt(r.min(), 0.02) || !floor.freeAt(r.max(), 0.02) ||
          !floor.freeAt(Eigen::Vector2d(r.min().x(), r.max().y()), 0.02) ||
          !floor.freeAt(Eigen::Vector2d(r.max().x(), r.min().y()), 0.02))
        continue;
      // Near a wall: within 0.4 m of some room edge.
      bool nearWall = false;
      for (const Rect& room2 : floor.rooms)
        nearWall |= r.min().x() - room2.min().x() < 0.4 || room2.max().x() - r.max().x() < 0.4 ||
                    r.min().y() - room2.min().y() < 0.4 || room2.max().y() - r.max().y() < 0.4;
      if (!nearWall && kind != 2) continue;
      ObstacleSpec o = block(kind == 0 ? "box" : (kind == 1 ? "table" : "pillar"),
                             {float(r.min().x()), float(r.min().y()), 0.0f},
                             {float(r.max().x()), float(r.max().y()), float(sz)}, randomLook(d, 0.25f, 0.6f));
      if (kind == 1) o.shape = ObstacleSpec::Shape::Table;
      room.obstacles.push_back(o);
      floor.clutter.push_back(r);
      ++placed;
      break;
    }
  }
  what = std::to_string(placed) + " pieces of clutter";
}

SensorKind kindOf(FamilyTeam t) {
  switch (t) {
    case FamilyTeam::Depth: return SensorKind::DepthCamera;
    case FamilyTeam::Laser: return SensorKind::Laser2D;
    case FamilyTeam::Stereo: return SensorKind::Stereo;
    case FamilyTeam::Mirror: return SensorKind::MirrorLaser;
    case FamilyTeam::Mixed: break;
  }
  return SensorKind::Laser2D;
}

RobotSpec drawRobot(Draw& d, int index, SensorKind kind, std::string& what) {
  RobotSpec r = teamRobot(index, SensorKind::DownLaser);
  r.cylinderBody = d.chance(0.4);
  const double across = d.uniform(0.3, 0.65);
  const double length = r.cylinderBody ? across : d.uniform(0.3, 0.7);
  const double width = r.cylinderBody ? across : across;
  r.body.size = {float(length), float(width), float(d.uniform(0.2, 0.45))};
  r.body.wheelClearance = float(d.uniform(0.02, 0.08));
  const bool mast = d.chance(0.6);
  if (mast) {
    const float side = float(d.uniform(0.06, 0.15));
    r.body.mastSize = {side, side, float(d.uniform(0.2, 0.5))};
    r.body.beaconRadius = float(d.uniform(0.04, 0.07));
    r.body.beaconHeight = float(d.uniform(0.06, 0.12));
  } else {
    r.body.mastSize = Eigen::Vector3f::Zero();
    r.body.beaconRadius = 0.0f;
    r.body.beaconHeight = 0.0f;
  }
  r.bodyLook = randomLook(d, 0.2f, 0.6f);
  r.speedScale = d.uniform(0.6, 1.4);
  // On top of the body at the front (inside the footprint, clear of the mast).
  const double front = 0.5 * length - 0.06;
  const double top = r.body.topOfBody();
  r.sensor.kind = kind;
  r.sensor.yawDeg = 0.0;
  char buf[240];
  const char* shape = r.cylinderBody ? "cylinder" : "box";
  switch (kind) {
    case SensorKind::Laser2D: {
      r.sensor.position = {front, 0.0, top + d.uniform(0.03, 0.12)};
      r.sensor.pitchDeg = d.uniform(-30.0, 30.0);
      r.sensor.laser.fovDeg = d.pick(std::vector<double>{180.0, 240.0, 270.0});
      r.sensor.laser.stepDeg = d.chance(0.5) ? 0.5 : 1.0;
      r.sensor.laser.maxRange = d.uniform(8.0, 20.0);
      r.sensor.laser.rangeNoise = d.uniform(0.005, 0.03);
      std::snprintf(buf, sizeof buf, "laser-2d pitched %+.0f deg, %.0f deg field at %.1f deg, noise %.0f mm",
                    r.sensor.pitchDeg, r.sensor.laser.fovDeg, r.sensor.laser.stepDeg, 1000 * r.sensor.laser.rangeNoise);
      break;
    }
    case SensorKind::DepthCamera: {
      DepthSpec& c = r.sensor.depth;
      r.sensor.position = {front, 0.0, top + d.uniform(0.03, 0.25)};
      r.sensor.pitchDeg = d.uniform(-20.0, 0.0);
      c.hfovDeg = d.uniform(55.0, 90.0);
      c.columns = d.integer(48, 72);
      c.rows = c.columns * 3 / 4;
      c.maxRange = d.uniform(4.0, 6.0);
      c.depthNoise0 = d.uniform(0.002, 0.006);
      c.depthNoise = d.uniform(0.001, 0.004);
      const int m = d.integer(0, 4);
      c.motion = m < 2 ? DepthSpec::Motion::Pan : (m < 4 ? DepthSpec::Motion::Nod : DepthSpec::Motion::Fixed);
      c.amplitudeDeg = c.motion == DepthSpec::Motion::Fixed ? 0.0 : d.uniform(15.0, 35.0);
      c.periodSeconds = d.uniform(3.0, 8.0);
      c.phase = d.uniform(0.0, 1.0);
      const char* motion = c.motion == DepthSpec::Motion::Pan ? "pans" : (c.motion == DepthSpec::Motion::Nod ? "nods" : "fixed");
      std::snprintf(buf, sizeof buf, "depth camera %.0f deg field, %dx%d, pitched %+.0f deg, %s %.0f deg every %.1f s",
                    c.hfovDeg, c.columns, c.rows, r.sensor.pitchDeg, motion, c.amplitudeDeg, c.periodSeconds);
      break;
    }
    case SensorKind::Stereo: {
      r.sensor.position = {front, 0.0, top + d.uniform(0.03, 0.2)};
      r.sensor.pitchDeg = d.uniform(-12.0, 0.0);
      r.sensor.stereo.hfovDeg = d.uniform(55.0, 70.0);
      r.sensor.stereo.columns = 96;
      r.sensor.stereo.rows = 72;
      r.sensor.stereo.maxRange = 5.0;
      std::snprintf(buf, sizeof buf, "stereo %.0f deg field, pitched %+.0f deg", r.sensor.stereo.hfovDeg, r.sensor.pitchDeg);
      break;
    }
    case SensorKind::MirrorLaser:
    default: {
      r.sensor.kind = SensorKind::MirrorLaser;
      r.sensor.position = {front, 0.0, top + d.uniform(0.03, 0.1)};
      r.sensor.pitchDeg = 0.0;
      r.sensor.mirror.stepDeg = 2.0;
      r.sensor.mirror.mirrorStepDeg = d.uniform(3.0, 5.0);
      r.sensor.mirror.maxRange = 8.0;
      r.sensor.mirror.rangeNoise = d.uniform(0.005, 0.02);
      std::snprintf(buf, sizeof buf, "mirror scanner, mirror step %.1f deg", r.sensor.mirror.mirrorStepDeg);
      break;
    }
  }
  char body[200];
  std::snprintf(body, sizeof body, "%s body %.2f x %.2f x %.2f m%s, speed x%.2f; ", shape, length, width,
                double(r.body.size.z()), mast ? fmt(", mast %.2f m", double(r.body.mastSize.z())).c_str() : ", no mast",
                r.speedScale);
  what = r.name + ": " + body + buf;
  return r;
}

/// Drives the team along its waypoints at constant speeds, a robot waiting (or backing off)
/// while its next step would bring it within its and a team-mate's footprint radii plus
/// `gap`: fills every robot's schedule and returns the positions per instant.
std::vector<std::vector<Eigen::Vector2d>> driveTeam(ScenarioSpec& s, double gap) {
  const std::size_t n = s.robots.size();
  std::vector<TrackPath> paths;
  for (const RobotSpec& r : s.robots) paths.push_back(TrackPath::polyline(r.waypoints));
  const double dt = 1.0 / s.frameRate;
  std::vector<double> arc(n, 0.0);
  std::vector<int> waited(n, 0);
  auto at = [&](std::size_t r, double a) {
    const Pose2 p = paths[r].poseAt(a);
    return Eigen::Vector2d(p.x, p.y);
  };
  std::vector<std::vector<Eigen::Vector2d>> pos;
  for (RobotSpec& r : s.robots) r.schedule.clear();
  const std::size_t cap = std::size_t(s.maxFramesPerRobot);
  for (std::size_t k = 0; k < cap; ++k) {
    if (k > 0) {
      for (std::size_t r = 0; r < n; ++r) {
        const double len = paths[r].length();
        if (arc[r] >= len) continue;
        const double step = s.track.speed * s.robots[r].speedScale * dt;
        auto clear = [&](double a) {
          const Eigen::Vector2d p = at(r, a), here = at(r, arc[r]);
          for (std::size_t q = 0; q < n; ++q) {
            if (q == r) continue;
            const Eigen::Vector2d o = at(q, arc[q]);
            const double need = s.robots[r].body.footprintRadius() + s.robots[q].body.footprintRadius() + gap;
            const double d = (p - o).norm();
            if (d < need && d <= (here - o).norm()) return false;  // closer than allowed, and not moving away
          }
          return true;
        };
        const double fwd = std::min(len, arc[r] + step);
        if (clear(fwd)) {
          arc[r] = fwd;
          waited[r] = 0;
        } else if (++waited[r] > 6 && clear(std::max(0.0, arc[r] - step))) {
          arc[r] = std::max(0.0, arc[r] - step);  // back off to let the other pass
        }
      }
    }
    std::vector<Eigen::Vector2d> p(n);
    for (std::size_t r = 0; r < n; ++r) {
      p[r] = at(r, arc[r]);
      s.robots[r].schedule.push_back(arc[r]);
    }
    pos.push_back(std::move(p));
    bool all = true;
    for (std::size_t r = 0; r < n; ++r) all &= arc[r] >= paths[r].length();
    if (all) break;
  }
  return pos;
}

double radiusOf(const RobotSpec& r) { return r.body.footprintRadius(); }

}  // namespace

const char* toString(FamilyTeam t) {
  switch (t) {
    case FamilyTeam::Depth: return "depth";
    case FamilyTeam::Laser: return "laser";
    case FamilyTeam::Stereo: return "stereo";
    case FamilyTeam::Mirror: return "mirror";
    case FamilyTeam::Mixed: return "mixed";
  }
  return "mixed";
}

FamilyDraw drawFamily(std::uint64_t seed) {
  Draw d(seed);
  FamilyDraw out;
  ScenarioSpec& s = out.spec;
  s.name = "family:" + std::to_string(seed);
  std::string roomWhat, clutterWhat;
  FreeFloor floor = drawRoom(d, s.room, roomWhat);
  drawClutter(d, s.room, floor, clutterWhat);

  const double t = d.uniform(0, 1);
  out.team = t < 0.25 ? FamilyTeam::Depth
                      : (t < 0.5 ? FamilyTeam::Laser : (t < 0.65 ? FamilyTeam::Stereo : (t < 0.8 ? FamilyTeam::Mirror : FamilyTeam::Mixed)));
  const int n = d.integer(2, 5);
  std::vector<std::string> robotWhat(static_cast<std::size_t>(n));
  const std::vector<SensorKind> kinds{SensorKind::DepthCamera, SensorKind::Laser2D, SensorKind::Stereo, SensorKind::MirrorLaser};
  for (int i = 0; i < n; ++i) {
    const SensorKind k = out.team == FamilyTeam::Mixed ? d.pick(kinds) : kindOf(out.team);
    s.robots.push_back(drawRobot(d, i, k, robotWhat[std::size_t(i)]));
  }

  s.track.kind = TrackKind::Waypoints;
  s.track.speed = d.uniform(0.2, 0.45);
  s.frameRate = d.uniform(2.0, 5.0);
  s.maxFramesPerRobot = 150;
  s.odometry.scaleSigma = d.uniform(0.005, 0.03);
  s.odometry.driftDegPerMetreSigma = d.uniform(0.3, 1.5);
  s.odometry.transNoise = d.uniform(0.003, 0.015);
  s.odometry.rotNoiseDeg = d.uniform(0.2, 0.8);
  s.measurement.rateHz = d.uniform(0.5, 2.0);
  s.measurement.sigmaXY = d.uniform(0.02, 0.06);
  s.measurement.sigmaThetaDeg = d.uniform(1.0, 3.0);

  // Routes: random waypoint polylines through the free floor; robots wait for each other
  // (TeamSimulator follows the schedules). Drawn again (up to 30 times) until every robot
  // comes within 1.8 m of a team-mate and nobody is stuck for most of the log.
  double bestScore = -1;
  std::vector<RobotSpec> best;
  for (int attempt = 0; attempt < 30; ++attempt) {
    for (int i = 0; i < n; ++i) {
      RobotSpec& r = s.robots[std::size_t(i)];
      const double margin = radiusOf(r) + 0.12;
      r.waypoints.clear();
      // A start clear of the team-mates' starts.
      Eigen::Vector2d start = floor.randomPoint(d, margin);
      for (int tries = 0; tries < 200; ++tries) {
        bool clear = true;
        for (int q = 0; q < i; ++q)
          clear &= (start - s.robots[std::size_t(q)].waypoints.front()).norm() >
                   radiusOf(r) + radiusOf(s.robots[std::size_t(q)]) + 0.3;
        if (clear) break;
        start = floor.randomPoint(d, margin);
      }
      r.waypoints.push_back(start);
      const int legs = d.integer(4, 8);
      for (int k = 0; k < legs; ++k) {
        for (int tries = 0; tries < 80; ++tries) {
          Eigen::Vector2d q = (!floor.doors.empty() && d.chance(0.3)) ? d.pick(floor.doors) : floor.randomPoint(d, margin);
          if ((q - r.waypoints.back()).norm() < 0.8 || !floor.freeAt(q, margin)) continue;
          if (!floor.freeSegment(r.waypoints.back(), q, margin)) continue;
          r.waypoints.push_back(q);
          break;
        }
      }
      if (r.waypoints.size() < 2) r.waypoints.push_back(r.waypoints.back() + Eigen::Vector2d(0.05, 0));
    }
    const auto pos = driveTeam(s, 0.15);
    std::vector<double> nearest(std::size_t(n), 1e9);
    std::size_t moving = 0, total = 0;
    for (std::size_t k = 0; k < pos.size(); ++k)
      for (int a = 0; a < n; ++a) {
        if (k > 0) {
          ++total;
          moving += (pos[k][std::size_t(a)] - pos[k - 1][std::size_t(a)]).norm() > 1e-6;
        }
        for (int b = a + 1; b < n; ++b) {
          const double dist = (pos[k][std::size_t(a)] - pos[k][std::size_t(b)]).norm();
          nearest[std::size_t(a)] = std::min(nearest[std::size_t(a)], dist);
          nearest[std::size_t(b)] = std::min(nearest[std::size_t(b)], dist);
        }
      }
    std::size_t meeting = 0;
    for (double v : nearest) meeting += v < 1.8;
    const double score = double(meeting) / n + (total ? double(moving) / double(total) : 0.0) +
                         (pos.size() >= 60 ? 1.0 : 0.0);
    if (score > bestScore) {
      bestScore = score;
      best = s.robots;
    }
    if (meeting == std::size_t(n) && pos.size() >= 60 && moving * 2 > total) break;
  }
  s.robots = best;

  out.summary.push_back(s.name + ": " + toString(out.team) + " team of " + std::to_string(n) + " robots");
  out.summary.push_back("room: " + roomWhat + "; " + clutterWhat);
  out.summary.push_back(fmt("driving %.2f m/s, %.1f frames/s; pose fixes %.1f Hz, %.0f mm", s.track.speed, s.frameRate,
                            s.measurement.rateHz, 1000 * s.measurement.sigmaXY) +
                        fmt(", %.1f deg", s.measurement.sigmaThetaDeg));
  for (const std::string& w : robotWhat) out.summary.push_back(w);
  return out;
}

std::string familyDescription() {
  return "family:SEED  a whole team drawn from SEED (any whole number): a rectangle, L-shaped or two-room-and-corridor\n"
         "              room with clutter; 2-5 robots with box or cylinder bodies, with or without a mast; a team of\n"
         "              depth cameras (55-90 deg, panning or nodding), 2-D lasers tilted -30..+30 deg, stereo cameras,\n"
         "              mirror scanners, or a mix; routes that bring robots close; random speeds and pose noise.\n"
         "              `ghostlab info sim:family:SEED` names what a seed drew. Seeds 1-99 are for tuning,\n"
         "              1000-1099 are held out (see `ghostlab eval --family`).";
}

}  // namespace ghostlab::sim
