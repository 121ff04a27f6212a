#pragma once
// Hand-built sessions for the io tests, and an exact comparison of two sessions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/model/Session.h"

namespace ghostlab::test {

/// Two robots (a down-laser and a stereo robot with colour), three frames each, moving on
/// noisy odometry with a measurement on one frame; truth labels on every frame, points
/// with awkward floats (tiny, huge, negative zero) so a lossy round trip shows.
inline Session handBuiltSession(bool withHand = true) {
  Session s;
  s.name = "hand-built";
  for (int r = 0; r < 2; ++r) {
    Robot rb;
    rb.id = r;
    rb.name = r == 0 ? "alpha" : "bravo";
    rb.sensor = r == 0 ? SensorKind::DownLaser : SensorKind::Stereo;
    rb.displayColour = {std::uint8_t(200 + r), 10, std::uint8_t(20 * r)};
    rb.body.colours[0] = {255, 0, 0};
    rb.body.colours[4] = {1, 2, 3};
    rb.body.wheelClearance = 0.0625f + 0.1f * float(r);
    rb.mount.translation() = Eigen::Vector3d(0.1, 0.0, 0.45 + 0.01 * r);
    rb.mount.linear() = Eigen::AngleAxisd(-0.3 - 0.1 * r, Eigen::Vector3d::UnitY()).toRotationMatrix();
    s.robots.push_back(rb);
  }
  Room room;
  room.size = {4.0f, 4.5f, 3.5f};
  room.obstacles.push_back({"table", Eigen::AlignedBox3f(Eigen::Vector3f(1, 1, 0), Eigen::Vector3f(1.8f, 1.6f, 0.75f)), {90, 60, 30}});
  s.room = room;
  unsigned seed = 12345;
  auto rnd = [&] {
    seed = seed * 1103515245u + 12345u;
    return float((seed >> 8) & 0xFFFF) / 65536.0f;
  };
  for (int k = 0; k < 3; ++k)
    for (int r = 0; r < 2; ++r) {
      FrameData d;
      d.meta.robot = r;
      d.meta.stamp = 0.1 * k + 0.05 * r + 1e-9;
      d.meta.truth = Pose2{1.0 + 0.3 * k, 2.0 + r, 0.1 * k};
      d.meta.odometry = Pose2{1.0 + 0.31 * k, 2.0 + r - 0.01 * k, 0.1 * k + 0.003};
      if (k == 1) d.meta.measurement = PoseMeasurement{Pose2{1.29, 2.0 + r, 0.1}, Eigen::Matrix3d::Identity() * 0.004};
      d.meta.droppedInvalid = std::size_t(7 * k + r);
      const std::size_t n = 5 + 3 * std::size_t(k) + std::size_t(r);
      for (std::size_t i = 0; i < n; ++i) {
        d.points.xyz.insert(d.points.xyz.end(), {1.0f + rnd(), rnd() - 0.5f, rnd() * 1e-7f});
        d.truth.push_back(i % 4 == 0 ? label::ghostOf(1 - r) : label::kStatic);
      }
      d.points.xyz[0] = -0.0f;
      d.points.xyz[1] = 3.4028e38f;
      d.points.xyz[2] = 1.17549435e-38f;
      if (r == 1) {
        for (std::size_t i = 0; i < n; ++i)
          d.points.rgb.insert(d.points.rgb.end(), {std::uint8_t(i), std::uint8_t(255 - i), std::uint8_t(7 * i)});
      } else {
        for (std::size_t i = 0; i < n; ++i) d.points.intensity.push_back(rnd() * 100.0f);
      }
      s.append(std::move(d), PoseSource::Filter);
    }
  if (withHand) {
    LabelLayer& h = s.editHandLabels();
    for (std::size_t i = 0; i < h.size(); i += 3) h.codes[i] = label::ghostOf(0);
    h.codes[1] = label::kStatic;
  }
  return s;
}

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expectSamePose(const Pose2& a, const Pose2& b, const std::string& what) {
  EXPECT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.theta, b.theta)) << what;
}

template <class M>
void expectSameMatrix(const M& a, const M& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(typename M::Scalar) * std::size_t(a.size())), 0) << what;
}

template <class T>
void expectSameBytes(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  EXPECT_TRUE(a.empty() || std::memcmp(a.data(), b.data(), sizeof(T) * a.size()) == 0) << what;
}

/// Every array and every piece of metadata equal, floats compared by their bits.
inline void expectSameSession(const Session& a, const Session& b) {
  EXPECT_EQ(a.name, b.name);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const Robot &x = a.robots[i], &y = b.robots[i];
    const std::string w = "robot " + std::to_string(i);
    EXPECT_EQ(x.id, y.id) << w;
    EXPECT_EQ(x.name, y.name) << w;
    EXPECT_EQ(x.sensor, y.sensor) << w;
    EXPECT_EQ(x.displayColour, y.displayColour) << w;
    EXPECT_EQ(x.body.colours, y.body.colours) << w;
    expectSameMatrix(x.body.size, y.body.size, w + " size");
    expectSameMatrix(x.body.mastSize, y.body.mastSize, w + " mast");
    EXPECT_EQ(x.body.wheelClearance, y.body.wheelClearance) << w;
    EXPECT_EQ(x.body.beaconRadius, y.body.beaconRadius) << w;
    EXPECT_EQ(x.body.beaconHeight, y.body.beaconHeight) << w;
    expectSameMatrix(x.body.centre, y.body.centre, w + " body centre");
    EXPECT_EQ(x.hasBody, y.hasBody) << w;
    expectSameMatrix(x.mount.matrix(), y.mount.matrix(), w + " mount");
  }
  ASSERT_EQ(a.room.has_value(), b.room.has_value());
  if (a.room) {
    expectSameMatrix(a.room->size, b.room->size, "room size");
    ASSERT_EQ(a.room->obstacles.size(), b.room->obstacles.size());
    for (std::size_t i = 0; i < a.room->obstacles.size(); ++i) {
      EXPECT_EQ(a.room->obstacles[i].name, b.room->obstacles[i].name);
      EXPECT_EQ(a.room->obstacles[i].colour, b.room->obstacles[i].colour);
      expectSameMatrix(a.room->obstacles[i].box.min(), b.room->obstacles[i].box.min(), "obstacle min");
      expectSameMatrix(a.room->obstacles[i].box.max(), b.room->obstacles[i].box.max(), "obstacle max");
    }
  }
  ASSERT_EQ(a.frames().size(), b.frames().size());
  for (std::size_t i = 0; i < a.frames().size(); ++i) {
    const Frame &x = a.frames()[i], &y = b.frames()[i];
    const std::string w = "frame " + std::to_string(i);
    EXPECT_EQ(x.meta.robot, y.meta.robot) << w;
    EXPECT_TRUE(sameBits(x.meta.stamp, y.meta.stamp)) << w;
    expectSamePose(x.meta.odometry, y.meta.odometry, w + " odometry");
    expectSamePose(x.meta.estimate, y.meta.estimate, w + " estimate");
    ASSERT_EQ(x.meta.truth.has_value(), y.meta.truth.has_value()) << w;
    if (x.meta.truth) expectSamePose(*x.meta.truth, *y.meta.truth, w + " truth");
    ASSERT_EQ(x.meta.measurement.has_value(), y.meta.measurement.has_value()) << w;
    if (x.meta.measurement) {
      expectSamePose(x.meta.measurement->pose, y.meta.measurement->pose, w + " measurement");
      expectSameMatrix(x.meta.measurement->covariance, y.meta.measurement->covariance, w + " measurement cov");
    }
    expectSameMatrix(x.meta.covariance, y.meta.covariance, w + " covariance");
    expectSameMatrix(x.meta.sensorPose.matrix(), y.meta.sensorPose.matrix(), w + " sensor pose");
    EXPECT_EQ(x.meta.droppedInvalid, y.meta.droppedInvalid) << w;
    EXPECT_EQ(x.offset, y.offset) << w;
    EXPECT_EQ(x.count, y.count) << w;
    expectSameBytes(x.localXyz, y.localXyz, w + " local xyz");
  }
  expectSameBytes(a.cloud().xyz, b.cloud().xyz, "cloud xyz");
  expectSameBytes(a.cloud().rgb, b.cloud().rgb, "cloud rgb");
  expectSameBytes(a.cloud().intensity, b.cloud().intensity, "cloud intensity");
  EXPECT_EQ(a.hasTruth(), b.hasTruth());
  EXPECT_EQ(a.truth().codes, b.truth().codes);
  EXPECT_EQ(a.hasHandLabels(), b.hasHandLabels());
  EXPECT_EQ(a.handLabels().codes, b.handLabels().codes);
}

}  // namespace ghostlab::test
