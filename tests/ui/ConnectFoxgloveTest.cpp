// The Connect tab's "ROS 2 (Foxglove bridge)" source through the viewer: a real Foxglove
// WebSocket server (tests/node/foxglove_team_server.mjs: @foxglove/ws-protocol's
// FoxgloveServer) publishing a simulated team on a loopback port; the viewer, asked to
// connect as the tab's button does, streams the whole team into the session it shows, fills
// the status table, and disconnects.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "tests/ros2/Ros2TestTools.h"
#include "ui/app/LiveBinding.h"
#include "ui/app/Viewer.h"
#include "ui/render/RenderBackend.h"

using namespace ghostlab;
using namespace ghostlab::ui;

TEST(ConnectFoxglove, TheTabStreamsARos2TeamThroughABridge) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  test::TempDir d;
  const int port = test::freeLoopbackPort();
  test::ChildProcess server({"node", test::nodeFolder() + "/foxglove_team_server.mjs", test::team().session.string(), "--port",
                             std::to_string(port), "--speed", "20"},
                            {}, (d / "server.log").string());
  for (int i = 0; i < 200 && !test::loopbackPortOpen(port); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(test::loopbackPortOpen(port)) << test::readText((d / "server.log").string());

  auto backend = makeBackend("osmesa", 640, 480);
  AppState st;
  st.panels.right = true;
  st.rightTab = RightTab::Connect;
  ViewerOptions o;
  o.recentFile = "-";
  Viewer v(*backend, o, st);
  ConnectTab& tab = v.live().tab;
  tab.transport = LiveTransport::FoxgloveBridge;  // what the radio button sets
  std::snprintf(tab.bridgeUrl, sizeof tab.bridgeUrl, "ws://127.0.0.1:%d", port);
  tab.connectRequested = true;                    // what the Connect button sets
  std::size_t frames = 0;
  for (const auto& [name, n] : test::team().framesPerRobot) frames += n;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (tab.frames < frames && std::chrono::steady_clock::now() < end) {
    v.frame({}, 1.0 / 30);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(tab.connected);
  EXPECT_TRUE(tab.masterUp) << tab.error;
  EXPECT_TRUE(tab.error.empty()) << tab.error;
  EXPECT_EQ(tab.frames, frames);
  EXPECT_EQ(tab.points, test::team().team.pointCount());
  EXPECT_GT(tab.received, frames);  // clouds, poses and tf
  EXPECT_EQ(tab.dropped, 0u);
  EXPECT_EQ(tab.queueLimit, 1024u);
  ASSERT_NE(v.session(), nullptr);
  EXPECT_EQ(v.session()->pointCount(), test::team().team.pointCount());
  ASSERT_EQ(tab.robots.size(), test::team().team.robots.size());
  for (const ConnectRow& r : tab.robots) {
    EXPECT_EQ(r.frames, test::team().framesPerRobot.at(r.name)) << r.name;
    EXPECT_EQ(r.points, test::team().pointsPerRobot.at(r.name)) << r.name;
  }
  v.live().disconnect();  // (the tab's button resets with the panel's next draw; this is what it leads to)
  EXPECT_FALSE(tab.connected);
}
