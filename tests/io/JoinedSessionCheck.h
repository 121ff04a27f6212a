#pragma once
// The live-join invariant, one check for ROS 1 and ROS 2: a session fused live from a team
// joined at t0 against the same log read offline from t0. Same robots (name, sensor, mount,
// body), same frames (robot, points, instants relative to each session's first frame: live
// counts time from its first frame, offline from the log's first pose), sensor poses within
// 1 mm and 0.05 degrees, and the position, body and occupancy masks equal. Prints one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/filters/FilterRegistry.h"
#include "core/model/Session.h"

namespace ghostlab::test {

inline double rotationDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180.0 / M_PI;
}

inline void expectJoinedEqualsOffline(const Session& joined, const Session& offline, const std::string& label) {
  ASSERT_EQ(joined.frames().size(), offline.frames().size());
  ASSERT_EQ(joined.pointCount(), offline.pointCount());
  ASSERT_EQ(joined.robots.size(), offline.robots.size());
  for (std::size_t r = 0; r < joined.robots.size(); ++r) {
    EXPECT_EQ(joined.robots[r].name, offline.robots[r].name);
    EXPECT_EQ(joined.robots[r].sensor, offline.robots[r].sensor);
    EXPECT_TRUE(joined.robots[r].mount.isApprox(offline.robots[r].mount, 1e-9));
    EXPECT_EQ(joined.robots[r].body.size, offline.robots[r].body.size);
    EXPECT_EQ(joined.robots[r].body.mastSize, offline.robots[r].body.mastSize);
  }
  double worstMm = 0, worstDeg = 0;
  for (std::size_t f = 0; f < joined.frames().size(); ++f) {
    const FrameMeta& a = joined.frames()[f].meta;
    const FrameMeta& b = offline.frames()[f].meta;
    ASSERT_EQ(a.robot, b.robot) << f;
    ASSERT_EQ(joined.frames()[f].count, offline.frames()[f].count) << f;
    EXPECT_NEAR(a.stamp - joined.frames()[0].meta.stamp, b.stamp - offline.frames()[0].meta.stamp, 1e-6) << f;
    worstMm = std::max(worstMm, 1000 * (a.sensorPose.translation() - b.sensorPose.translation()).norm());
    worstDeg = std::max(worstDeg, rotationDeg(a.sensorPose, b.sensorPose));
  }
  EXPECT_LT(worstMm, 1.0);
  EXPECT_LT(worstDeg, 0.05);
  bool masksEqual = true;
  for (const std::string filter : {"position", "body", "occupancy"}) {
    const Mask a = makeFilter(filter)->run(joined), b = makeFilter(filter)->run(offline);
    masksEqual = masksEqual && a == b;
    EXPECT_TRUE(a == b) << filter << ": " << std::count(a.begin(), a.end(), 0) << " removed live, "
                        << std::count(b.begin(), b.end(), 0) << " offline";
  }
  std::printf("[ join %s ] frames %zu, points %zu, pose error %.4f mm / %.5f deg, masks %s\n", label.c_str(),
              joined.frames().size(), joined.pointCount(), worstMm, worstDeg, masksEqual ? "equal" : "DIFFER");
}

}  // namespace ghostlab::test
