// A Foxglove server that floods faster than the ingest: a real FoxgloveServer
// (tests/node/foxglove_team_server.mjs, @foxglove/ws-protocol on `ws`) publishing the
// fig8-laser team as fast as it can, while the source's worker is held (the ingest as slow
// as it gets). The bounded queue fills; from then on the newest clouds are dropped and
// counted, poses and tf still queue; next() answers all along (the window's frame loop is
// never held up by the queue or the worker); once the worker goes on, every cloud that was
// queued becomes a frame, and received = published, dropped = the clouds refused.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <future>
#include <regex>
#include <thread>

#include "io/ros2/FoxgloveLiveSource.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;

namespace {

/// "published N" from the server's log, once it is there (0 before).
std::size_t publishedCount(const std::filesystem::path& log) {
  std::smatch m;
  const std::string text = test::readText(log);
  return std::regex_search(text, m, std::regex("published (\\d+)")) ? std::stoul(m[1]) : 0;
}

}  // namespace

TEST(Ros2Flood, ABoundedQueueDropsTheNewestCloudsKeepsThePosesAndNeverHoldsTheCaller) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  test::TempDir d;
  const int port = test::freeLoopbackPort();
  test::ChildProcess server({"node", test::nodeFolder() + "/foxglove_team_server.mjs", test::team().session.string(),
                             "--port", std::to_string(port), "--speed", "0"},
                            {}, (d / "server.log").string());
  for (int i = 0; i < 400 && !test::loopbackPortOpen(port); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  ASSERT_TRUE(test::loopbackPortOpen(port)) << test::readText(d / "server.log");

  std::size_t clouds = 0;
  for (const auto& [name, n] : test::team().framesPerRobot) clouds += n;
  std::promise<void> go;
  std::shared_future<void> released = go.get_future().share();
  io::FoxgloveLiveOptions o;
  o.url = "ws://127.0.0.1:" + std::to_string(port);
  // Room for a quarter of the stream: the team sends about three small messages a cloud, and
  // they may take up to four times this many places, so every pose and tf fits.
  o.queueMessages = clouds;
  o.beforeIngest = [released] { released.wait(); };
  io::FoxgloveLiveSource src(o);

  // The flood, the worker held: the caller's next() answers throughout.
  std::size_t calls = 0, published = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  FrameData f;
  PoseSource how;
  while (std::chrono::steady_clock::now() < deadline) {
    EXPECT_FALSE(src.next(f, how));  // nothing is ingested while the worker waits
    ++calls;
    if (published == 0) published = publishedCount(d / "server.log");
    if (published > 0 && src.transportFaults().received == published) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_GT(published, clouds) << test::readText(d / "server.log");
  const io::FoxgloveFaults flood = src.transportFaults();
  EXPECT_EQ(flood.received, published);  // nothing lost between the server and the queue
  EXPECT_GT(calls, 10u);
  EXPECT_GT(flood.droppedClouds, clouds / 2);
  EXPECT_LT(flood.droppedClouds, clouds);
  EXPECT_EQ(flood.dropped, flood.droppedClouds) << "a pose or tf message was dropped: " << flood.lastProblem;
  EXPECT_GE(flood.queuePeak, o.queueMessages);
  EXPECT_NE(flood.lastProblem.find("the ingest falls behind the server"), std::string::npos) << flood.lastProblem;

  // The worker goes on: every queued cloud becomes a frame, placed by the poses kept.
  go.set_value();
  src.close();
  std::size_t frames = 0;
  std::set<int> robots;
  while (src.next(f, how)) {
    ++frames;
    robots.insert(f.meta.robot);
  }
  EXPECT_EQ(frames, clouds - flood.droppedClouds);
  std::printf("flood: %zu published, %zu received, %zu of %zu clouds dropped, queue peak %zu of %zu, %zu frames fused, %zu next() calls answered while held\n",
              published, flood.received, flood.droppedClouds, clouds, flood.queuePeak, o.queueMessages, frames, calls);
  EXPECT_EQ(robots.size(), test::team().framesPerRobot.size());
  EXPECT_EQ(src.faults().late, 0u);
}
