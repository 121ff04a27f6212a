#include "core/model/Session.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ghostlab {

Eigen::AlignedBox3f FusedCloud::bounds() const {
  Eigen::AlignedBox3f b;
  for (std::size_t i = 0; i < size(); ++i) b.extend(point(i));
  return b;
}

void Session::reserve(std::size_t frames, std::size_t points) {
  frames_.reserve(frames);
  cloud_.xyz.reserve(3 * points);
  cloud_.rgb.reserve(3 * points);
  cloud_.intensity.reserve(points);
  truth_.codes.reserve(points);
}

std::size_t Session::append(FrameData&& data, PoseSource source) {
  const int r = data.meta.robot;
  if (r < 0 || std::size_t(r) >= robots.size())
    throw std::invalid_argument("frame names robot " + std::to_string(r) + " but the session has " +
                                std::to_string(robots.size()) + " robots");
  const std::size_t n = data.points.size();
  if (!data.truth.empty() && data.truth.size() != n)
    throw std::invalid_argument("frame has " + std::to_string(n) + " points but " +
                                std::to_string(data.truth.size()) + " truth labels");
  if (filters_.size() < robots.size()) {
    filters_.resize(robots.size());
    lastOdom_.resize(robots.size());
    framesOfRobot_.resize(robots.size());
  }

  FrameMeta& m = data.meta;
  if (source == PoseSource::Filter) {
    PoseFilter& pf = filters_[std::size_t(r)];
    if (!pf.initialised()) {
      if (m.measurement) pf.reset(m.measurement->pose, m.measurement->covariance);
      else pf.reset(m.odometry, Eigen::Matrix3d::Zero());
    } else {
      pf.predict(*lastOdom_[std::size_t(r)], m.odometry);
      if (m.measurement) pf.update(m.measurement->pose, m.measurement->covariance);
    }
    lastOdom_[std::size_t(r)] = m.odometry;
    m.estimate = pf.pose();
    m.covariance = pf.covariance();
    m.sensorPose = m.estimate.toIsometry() * robots[std::size_t(r)].mount;
  }

  Frame f;
  f.meta = m;
  f.offset = cloud_.size();
  f.count = n;
  f.localXyz = std::move(data.points.xyz);
  const std::size_t frameIndex = frames_.size();

  cloud_.xyz.resize(cloud_.xyz.size() + 3 * n);
  if (data.points.hasColour()) {
    hasColour_ = true;
    cloud_.rgb.insert(cloud_.rgb.end(), data.points.rgb.begin(), data.points.rgb.end());
  } else {
    cloud_.rgb.resize(cloud_.rgb.size() + 3 * n, std::uint8_t(180));
  }
  // Intensity is stored from the first frame that has one that is not 0 (earlier points
  // get 0): until then, none is stored (FusedCloud::intensityAt reads 0), the same either way.
  const auto& in = data.points.intensity;
  const bool frameHasIntensity = std::any_of(in.begin(), in.end(), [](float v) { return v != 0.0f; });
  if (frameHasIntensity && cloud_.intensity.empty()) cloud_.intensity.assign(f.offset, 0.0f);
  if (frameHasIntensity) cloud_.intensity.insert(cloud_.intensity.end(), in.begin(), in.end());
  else if (!cloud_.intensity.empty()) cloud_.intensity.resize(cloud_.intensity.size() + n, 0.0f);
  registerPoints(f, f.offset);

  if (!data.truth.empty() && !hasTruth_) {
    truth_.codes.assign(f.offset, label::kUnknown);
    hasTruth_ = true;
  }
  if (hasTruth_) {
    if (data.truth.empty()) truth_.codes.resize(truth_.codes.size() + n, label::kUnknown);
    else truth_.codes.insert(truth_.codes.end(), data.truth.begin(), data.truth.end());
  }
  if (hasHand_) hand_.codes.resize(hand_.codes.size() + n, label::kUnknown);

  framesOfRobot_[std::size_t(r)].push_back(frameIndex);
  frames_.push_back(std::move(f));
  return frameIndex;
}

bool Session::intensityVaries() const {
  const auto& in = cloud_.intensity;
  auto first = std::find_if(in.begin(), in.end(), [](float x) { return std::isfinite(x); });
  return first != in.end() && std::any_of(first, in.end(), [v = *first](float x) { return std::isfinite(x) && x != v; });
}

std::size_t Session::frameOfPoint(std::size_t point) const {
  if (point >= pointCount())
    throw std::out_of_range("session: point " + std::to_string(point) + " of " + std::to_string(pointCount()));
  // The last frame starting at or before the point holds it: an empty frame starts where
  // the next one does, so the last of those is never empty.
  auto it = std::upper_bound(frames_.begin(), frames_.end(), point,
                             [](std::size_t p, const Frame& f) { return p < f.offset; });
  return std::size_t(it - frames_.begin()) - 1;
}

void Session::registerPoints(const Frame& f, std::size_t first) {
  const Eigen::Matrix3f R = f.meta.sensorPose.linear().cast<float>();
  const Eigen::Vector3f t = f.meta.sensorPose.translation().cast<float>();
  const float* src = f.localXyz.data();
  float* dst = cloud_.xyz.data() + 3 * first;
  for (std::size_t i = 0; i < f.count; ++i) {
    const Eigen::Vector3f w = R * Eigen::Map<const Eigen::Vector3f>(src + 3 * i) + t;
    dst[3 * i] = w.x();
    dst[3 * i + 1] = w.y();
    dst[3 * i + 2] = w.z();
  }
}

void Session::setFramePose(std::size_t frame, const Pose2& estimate, const Eigen::Matrix3d& cov) {
  Frame& f = frames_.at(frame);
  f.meta.estimate = estimate;
  f.meta.covariance = cov;
  f.meta.sensorPose = estimate.toIsometry() * robots.at(std::size_t(f.meta.robot)).mount;
  registerPoints(f, f.offset);
}

void Session::setClasses(LabelClasses classes) {
  if (hasHand_) hand_ = recodeLabels(hand_, classes_, classes);
  classes_ = std::move(classes);
}

void Session::setTruth(LabelLayer layer) {
  if (layer.size() != cloud_.size())
    throw std::invalid_argument("truth layer has " + std::to_string(layer.size()) +
                                " labels for " + std::to_string(cloud_.size()) + " points");
  truth_ = std::move(layer);
  hasTruth_ = true;
}

LabelLayer& Session::editHandLabels() {
  if (!hasHand_) {
    hand_.codes.assign(cloud_.size(), label::kUnknown);
    hasHand_ = true;
  }
  return hand_;
}

void Session::setHandLabels(LabelLayer layer) {
  if (layer.size() != cloud_.size())
    throw std::invalid_argument("hand-label layer has " + std::to_string(layer.size()) +
                                " labels for " + std::to_string(cloud_.size()) + " points");
  hand_ = std::move(layer);
  hasHand_ = true;
}

bool Session::poseAt(int robot, double t, bool truth, Pose2& out) const {
  if (robot < 0 || std::size_t(robot) >= framesOfRobot_.size()) return false;
  const auto& idx = framesOfRobot_[std::size_t(robot)];
  if (idx.empty()) return false;
  auto poseOf = [&](std::size_t fi, Pose2& p) {
    const FrameMeta& m = frames_[fi].meta;
    if (truth) {
      if (!m.truth) return false;
      p = *m.truth;
    } else {
      p = m.estimate;
    }
    return true;
  };
  // Frames of one robot arrive in time order; find the first with stamp >= t.
  auto it = std::lower_bound(idx.begin(), idx.end(), t,
                             [&](std::size_t fi, double tt) { return frames_[fi].meta.stamp < tt; });
  if (it == idx.begin()) return poseOf(*it, out);
  if (it == idx.end()) return poseOf(idx.back(), out);
  Pose2 a, b;
  if (!poseOf(*(it - 1), a) || !poseOf(*it, b)) return false;
  const double ta = frames_[*(it - 1)].meta.stamp, tb = frames_[*it].meta.stamp;
  const double s = tb > ta ? (t - ta) / (tb - ta) : 0.0;
  out.x = a.x + s * (b.x - a.x);
  out.y = a.y + s * (b.y - a.y);
  out.theta = Pose2::wrapAngle(a.theta + s * Pose2::wrapAngle(b.theta - a.theta));
  return true;
}

bool Session::estimatedPoseAt(int robot, double t, Pose2& out) const { return poseAt(robot, t, false, out); }
bool Session::truePoseAt(int robot, double t, Pose2& out) const { return poseAt(robot, t, true, out); }

double Session::startTime() const { return frames_.empty() ? 0.0 : frames_.front().meta.stamp; }
double Session::endTime() const {
  double e = 0;
  for (const Frame& f : frames_) e = std::max(e, f.meta.stamp);
  return e;
}

}  // namespace ghostlab
