#include "ui/scene/CameraPose.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

namespace ghostlab::ui {
namespace {

constexpr double kDeg = M_PI / 180.0;
constexpr double kMargin = 1.05;  // a little air around the framed box

std::invalid_argument badView(std::string_view text) {
  return std::invalid_argument("unknown view '" + std::string(text) +
                               "' (expected top, front, side, iso or robot:ID@TIME, e.g. robot:0@2.5)");
}

/// Camera looking along -toCamera with `up`, at the distance that fits every corner of `box`.
CameraPose fitBox(const Eigen::Vector3d& toCamera, const Eigen::Vector3d& upHint, const Eigen::AlignedBox3d& box,
                  double aspect, double viewAngleDeg) {
  const Eigen::Vector3d d = toCamera.normalized();
  Eigen::Vector3d up = (upHint - upHint.dot(d) * d).normalized();
  const Eigen::Vector3d right = up.cross(d);  // camera x
  const double tanV = std::tan(0.5 * viewAngleDeg * kDeg);
  const double tanH = tanV * std::max(aspect, 1e-3);
  const Eigen::Vector3d c = box.center();
  double dist = 0;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k)) - c;
    const double along = p.dot(d);
    dist = std::max(dist, along + std::abs(p.dot(right)) / tanH);
    dist = std::max(dist, along + std::abs(p.dot(up)) / tanV);
  }
  if (!(dist > 0)) dist = 1;
  CameraPose cam;
  cam.focalPoint = c;
  cam.position = c + d * dist * kMargin;
  cam.viewUp = up;
  cam.viewAngleDeg = viewAngleDeg;
  return cam;
}

}  // namespace

ViewSpec parseViewSpec(std::string_view text) {
  if (text == "top") return {ViewPreset::Top};
  if (text == "front") return {ViewPreset::Front};
  if (text == "side") return {ViewPreset::Side};
  if (text == "iso") return {ViewPreset::Iso};
  constexpr std::string_view prefix = "robot:";
  if (text.substr(0, prefix.size()) != prefix) throw badView(text);
  const std::string_view rest = text.substr(prefix.size());
  const auto at = rest.find('@');
  if (at == std::string_view::npos) throw badView(text);
  ViewSpec v{ViewPreset::Robot};
  const std::string_view id = rest.substr(0, at);
  auto r1 = std::from_chars(id.data(), id.data() + id.size(), v.robot);
  if (r1.ec != std::errc() || r1.ptr != id.data() + id.size() || v.robot < 0) throw badView(text);
  const std::string t(rest.substr(at + 1));
  std::size_t used = 0;
  try {
    v.time = std::stod(t, &used);
  } catch (const std::exception&) {
    throw badView(text);
  }
  if (used != t.size() || !std::isfinite(v.time)) throw badView(text);
  return v;
}

std::string toString(const ViewSpec& v) {
  switch (v.preset) {
    case ViewPreset::Top: return "top";
    case ViewPreset::Front: return "front";
    case ViewPreset::Side: return "side";
    case ViewPreset::Iso: return "iso";
    case ViewPreset::Robot: {
      char buf[64];
      std::snprintf(buf, sizeof buf, "robot:%d@%g", v.robot, v.time);
      return buf;
    }
  }
  return "iso";
}

Eigen::AlignedBox3d sceneBounds(const Session& s) {
  if (s.room) return s.room->bounds().cast<double>();
  if (s.cloud().empty()) return sceneBoundsOfCloud({}, 0);
  return sceneBoundsOfCloud(s.cloud().bounds(), s.cloud().size());
}

Eigen::AlignedBox3d sceneBoundsOfCloud(const Eigen::AlignedBox3f& cloud, std::size_t points) {
  if (points == 0) return Eigen::AlignedBox3d(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  Eigen::AlignedBox3d b = cloud.cast<double>();
  if (b.sizes().minCoeff() < 1e-6) b.extend(b.center() + Eigen::Vector3d::Constant(1e-3));
  return b;
}

CameraPose framePreset(ViewPreset preset, const Eigen::AlignedBox3d& box, double aspect, double viewAngleDeg,
                       UpConvention upConvention) {
  const UpFrame f = upFrame(upConvention);
  const Eigen::Vector3d up = f.up, forward = f.forward, right = f.right();
  switch (preset) {
    case ViewPreset::Top: return fitBox(up, forward, box, aspect, viewAngleDeg);
    case ViewPreset::Front: return fitBox(-forward, up, box, aspect, viewAngleDeg);
    case ViewPreset::Side: return fitBox(right, up, box, aspect, viewAngleDeg);
    case ViewPreset::Iso:
    case ViewPreset::Robot: break;
  }
  return fitBox(-right - forward + up, up, box, aspect, viewAngleDeg);
}

CameraPose robotSensorView(const Session& s, int robot, double time) {
  if (robot < 0 || std::size_t(robot) >= s.robots.size())
    throw std::invalid_argument("view robot:" + std::to_string(robot) + ": the session has " +
                                std::to_string(s.robots.size()) + " robots (ids 0.." +
                                std::to_string(int(s.robots.size()) - 1) + ")");
  CameraPose cam;
  cam.viewAngleDeg = 60;
  if (!s.robots[std::size_t(robot)].hasBody) {
    const Frame *before = nullptr, *first = nullptr;
    for (const Frame& f : s.frames()) {
      if (f.meta.robot != robot) continue;
      if (f.meta.stamp <= time && (!before || f.meta.stamp >= before->meta.stamp)) before = &f;
      if (!first || f.meta.stamp < first->meta.stamp) first = &f;
    }
    if (!first) throw std::invalid_argument("view robot:" + std::to_string(robot) + ": the sensor has no frames");
    const Eigen::Isometry3d& sensor = (before ? before : first)->meta.sensorPose;
    const UpFrame axes = upFrame(s.up);
    cam.position = sensor.translation();
    cam.focalPoint = cam.position + sensor.linear() * axes.sensorLook;
    cam.viewUp = sensor.linear() * axes.sensorUp;
    return cam;
  }
  Pose2 pose;
  if (!s.estimatedPoseAt(robot, time, pose) && !s.truePoseAt(robot, time, pose))
    throw std::invalid_argument("view robot:" + std::to_string(robot) + ": the robot has no frames");
  const Eigen::Isometry3d sensor = pose.toIsometry() * s.robots[std::size_t(robot)].mount;
  cam.position = sensor.translation();
  cam.focalPoint = cam.position + sensor.linear().col(0);
  cam.viewUp = sensor.linear().col(2);
  return cam;
}

ViewSpec firstLookView(const Session& s) {
  const bool lone = !s.robots.empty() && std::none_of(s.robots.begin(), s.robots.end(), [](const Robot& r) { return r.hasBody; });
  return {lone && s.up != UpConvention::ZUp ? ViewPreset::Front : ViewPreset::Iso};
}

CameraPose cameraFor(const Session& s, const ViewSpec& view, double aspect) {
  if (view.preset == ViewPreset::Robot) return robotSensorView(s, view.robot, view.time);
  return framePreset(view.preset, sceneBounds(s), aspect, 30, s.up);
}

CameraPose cameraFor(const Session& s, const ViewSpec& view, double aspect, const Eigen::AlignedBox3d& bounds) {
  if (view.preset == ViewPreset::Robot) return robotSensorView(s, view.robot, view.time);
  return framePreset(view.preset, bounds, aspect, 30, s.up);
}

CameraPose focusOn(const CameraPose& from, const Eigen::AlignedBox3d& box, double aspect) {
  Eigen::Vector3d dir = from.position - from.focalPoint;
  if (dir.norm() < 1e-12) dir = {-1, -1, 1};
  Eigen::AlignedBox3d b = box;
  if (b.isEmpty()) return from;
  if (b.sizes().maxCoeff() < 1e-3) {  // a point: frame 10 cm around it
    const Eigen::Vector3d c = b.center();
    b = Eigen::AlignedBox3d(c - Eigen::Vector3d::Constant(0.05), c + Eigen::Vector3d::Constant(0.05));
  }
  return fitBox(dir, from.viewUp, b, aspect, from.viewAngleDeg);
}

}  // namespace ghostlab::ui
