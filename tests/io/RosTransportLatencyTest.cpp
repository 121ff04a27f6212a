// Transport latency in the per-robot status: a replayed bag (stamps from the recording's
// day) shows its delivery delay, not the recording's age; a restart measures it again.
#if GHOSTLAB_WITH_ROS
#include <gtest/gtest.h>

#include <cstring>

#include "io/ros/LiveIngest.h"
#include "io/ros/TransportLatency.h"

using namespace ghostlab::io;

TEST(RosTransportLatency, RelativeToTheFastestMessageSoFar) {
  TransportLatency l;
  // Recorded a day ago at 10 Hz; the first message took the least time.
  const double recorded = 1.7e9, day = 86400.0, wall = recorded + day;
  EXPECT_DOUBLE_EQ(l.observe(recorded + 0.0, wall + 0.000), 0.0);
  EXPECT_NEAR(l.observe(recorded + 0.1, wall + 0.130), 0.030, 1e-6);
  EXPECT_NEAR(l.observe(recorded + 0.2, wall + 0.205), 0.005, 1e-6);
  EXPECT_NEAR(l.age(), day + 0.005, 1e-6);  // what the table showed before
  EXPECT_NEAR(l.mean(), (0.0 + 0.030 + 0.005) / 3, 1e-6);
  EXPECT_EQ(l.count(), 3u);
  // A slow first message: a faster one later becomes the reference, never below 0.
  TransportLatency slow;
  EXPECT_DOUBLE_EQ(slow.observe(0.0, 5.5), 0.0);
  EXPECT_DOUBLE_EQ(slow.observe(1.0, 6.0), 0.0);   // offset 5.5 -> 5.0
  EXPECT_NEAR(slow.observe(2.0, 7.25), 0.25, 1e-9);
  // The clocks agree (a live robot): latency relative to the best, age absolute.
  TransportLatency live;
  live.observe(100.0, 100.02);
  EXPECT_NEAR(live.observe(100.1, 100.15), 0.03, 1e-9);
  EXPECT_NEAR(live.age(), 0.05, 1e-9);
  // A replay started again (earlier stamps): restart() measures the offset again.
  l.restart();
  EXPECT_DOUBLE_EQ(l.observe(recorded, wall + 60.0), 0.0);
  EXPECT_NEAR(l.observe(recorded + 0.1, wall + 60.12), 0.02, 1e-6);
}

TEST(RosTransportLatency, LiveIngestStatusShowsTransportLatencyOfAReplayedBag) {
  LiveIngest in({0.0, 2.0, 2.0});
  const int r = in.addRobot("robot1");
  std::vector<std::uint8_t> bytes(12, 0);
  CloudView v;
  v.width = 1;
  v.pointStep = 12;
  v.rowStep = 12;
  v.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  v.data = bytes.data();
  v.dataSize = bytes.size();
  const double recorded = 1.4e9, wall = 1.8e9;  // years apart
  in.onCloud(r, recorded, "", v, wall);
  in.onCloud(r, recorded + 0.5, "", v, wall + 0.54);
  auto st = in.status(wall + 0.6);
  ASSERT_EQ(st.size(), 1u);
  EXPECT_NEAR(st[0].latency, 0.04, 1e-6);
  EXPECT_NEAR(st[0].meanLatency, 0.02, 1e-6);
  EXPECT_NEAR(st[0].age, wall - recorded + 0.04, 1e-3);
  // Silent past staleAfter, then the replay restarts from its first stamp: measured afresh.
  in.tick(wall + 5.0);
  in.onCloud(r, recorded, "", v, wall + 10.0);
  st = in.status(wall + 10.0);
  EXPECT_EQ(st[0].reconnects, 1u);
  EXPECT_NEAR(st[0].latency, 0.0, 1e-9);
}
#endif  // GHOSTLAB_WITH_ROS
