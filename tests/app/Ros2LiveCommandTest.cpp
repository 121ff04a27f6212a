// `ghostlab live --url ws://...` against a real Foxglove WebSocket server started by the test
// on a loopback port (tests/node/foxglove_team_server.mjs: @foxglove/ws-protocol's
// FoxgloveServer on `ws`, the protocol foxglove_bridge speaks), publishing a simulated team
// as CDR: the whole team is fused; the server restarting, a channel unadvertised
// mid-stream, malformed frames and a message for an unknown subscription are counted and
// survived; a server speaking neither subprotocol is a clear error.
#include <gtest/gtest.h>

#include "CommandRun.h"
#include "tests/ros2/Ros2TestTools.h"

using namespace ghostlab;

namespace {

struct LiveRun {
  int code = -1;
  nlohmann::json report;
  std::string err;
};

/// Starts the team server with `serverArgs`, runs `ghostlab live --url` expecting
/// `expectFrames` frames (0: the whole team), returns the JSON report.
LiveRun liveAgainstServer(const std::string& serverArgs, double duration = 60, std::size_t expectFrames = 0) {
  ghostlab::testing::ScratchDir d("live-foxglove");
  const int port = test::freeLoopbackPort();
  std::vector<std::string> argv{"node", test::nodeFolder() + "/foxglove_team_server.mjs", test::team().session.string(),
                                "--port", std::to_string(port)};
  std::istringstream extra(serverArgs);
  for (std::string a; extra >> a;) argv.push_back(a);
  test::ChildProcess server(argv, {}, d / "server.log");
  for (int i = 0; i < 200 && !test::loopbackPortOpen(port); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  EXPECT_TRUE(test::loopbackPortOpen(port)) << test::readText(d / "server.log");
  std::size_t frames = expectFrames;
  if (frames == 0)
    for (const auto& [name, n] : test::team().framesPerRobot) frames += n;
  const auto r = ghostlab::testing::runGhostlab("live --url ws://127.0.0.1:" + std::to_string(port) + " --expect-frames " +
                                                    std::to_string(frames) + " --duration " + std::to_string(duration) +
                                                    " --json",
                                                d.path);
  LiveRun out;
  out.code = r.code;
  out.err = r.err + "\nserver: " + test::readText(d / "server.log");
  try {
    out.report = nlohmann::json::parse(r.out);
  } catch (const std::exception&) {
    ADD_FAILURE() << "live printed no JSON: " << r.out << out.err;
  }
  return out;
}

void expectWholeTeam(const LiveRun& r) {
  ASSERT_EQ(r.code, 0) << r.err;
  std::map<std::string, std::pair<std::size_t, std::size_t>> got, want;
  for (const auto& rb : r.report["robots"]) got[rb["name"]] = {rb["frames"].get<std::size_t>(), rb["points"].get<std::size_t>()};
  for (const auto& [name, n] : test::team().framesPerRobot) want[name] = {n, test::team().pointsPerRobot.at(name)};
  EXPECT_EQ(got, want);
  EXPECT_EQ(r.report["points"].get<std::size_t>(), test::team().team.pointCount());
  EXPECT_EQ(r.report["transport"]["subprotocol"], "foxglove.websocket.v1");
}

TEST(LiveFoxglove, FusesTheWholeTeam) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  const LiveRun r = liveAgainstServer("--speed 20");
  expectWholeTeam(r);
  const auto& t = r.report["transport"];
  for (const char* k : {"dropped", "unknown_subscription", "malformed_frames", "undecodable", "unadvertised", "disconnects"})
    EXPECT_EQ(t[k], 0) << k;
  EXPECT_GT(t["received"].get<std::size_t>(), r.report["frames"].get<std::size_t>());  // clouds, poses and tf
  EXPECT_EQ(t["dropped_clouds"], 0);
  EXPECT_EQ(r.report["faults"]["late"], 0);
}

TEST(LiveFoxglove, ServerRestartsAndTheRobotsAreKept) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  const LiveRun r = liveAgainstServer("--speed 20 --restart-after 700");
  expectWholeTeam(r);
  EXPECT_EQ(r.report["transport"]["disconnects"], 1);
  EXPECT_EQ(r.report["transport"]["reconnects"], 1);
  EXPECT_EQ(r.report["robots_joined"], 2);
  EXPECT_EQ(r.report["faults"]["master_lost"], 1);
}

TEST(LiveFoxglove, ChannelUnadvertisedMidStream) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  const LiveRun r = liveAgainstServer("--speed 20 --unadvertise-after 300");
  expectWholeTeam(r);  // the clouds keep coming; the estimate topic still poses them
  EXPECT_EQ(r.report["transport"]["unadvertised"], 1);
  EXPECT_NE(r.report["transport"]["last_problem"].get<std::string>().find("/odom) was unadvertised mid-stream"),
            std::string::npos) << r.report["transport"];
}

TEST(LiveFoxglove, MalformedFramesAndUnknownSubscriptionsAreCounted) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  const LiveRun r = liveAgainstServer("--speed 20 --garbage");
  expectWholeTeam(r);
  EXPECT_EQ(r.report["transport"]["malformed_frames"], 2);  // a truncated binary frame, a text frame that is not JSON
  EXPECT_EQ(r.report["transport"]["unknown_subscription"], 1);
}

TEST(LiveFoxglove, UnderAbuseEverythingAcceptedIsFusedAndEverythingRefusedCounted) {
  // 20 server restarts (with garbage after each), stamps of the first robot jumping 3 hours
  // forward and back every 25th message, the second robot vanishing mid-frame after 700
  // messages, at 20x the recorded rate.
  GHOSTLAB_REQUIRE_NODE_MODULES();
  const std::string abuse = "--speed 20 --restart-every 75 --jump-stamps 25 --vanish-after 700 --garbage";
  std::string counts;
  ASSERT_EQ(test::runCommand("cd " + test::nodeFolder() + " && node foxglove_team_server.mjs " +
                                 test::team().session.string() + " --port 1 " + abuse + " --count-only",
                             &counts),
            0) << counts;
  std::map<std::string, std::string> c;
  {
    std::istringstream in(counts);
    for (std::string k, v; in >> k >> v;) c[k] = v;
  }
  auto n = [&](const char* k) { return std::stoul(c.at(k)); };
  const std::size_t frames = n("clouds") - n("jumped_clouds");
  const LiveRun r = liveAgainstServer(abuse, 150, frames);
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json& j = r.report;
  std::printf("abuse: %s; fused %zu frames, %zu points; transport %s; faults %s; peak RSS %.0f MB\n", counts.c_str(),
              j["frames"].get<std::size_t>(), j["points"].get<std::size_t>(), j["transport"].dump().c_str(),
              j["faults"].dump().c_str(), j["peak_rss_mb"].get<double>());
  // The session is exactly the frames that were accepted.
  EXPECT_EQ(j["frames"].get<std::size_t>(), frames);
  EXPECT_EQ(j["points"].get<std::size_t>(), test::team().team.pointCount() - n("jumped_points") - n("vanished_points"));
  std::map<std::string, std::size_t> got;
  for (const auto& rb : j["robots"]) got[rb["name"]] = rb["frames"].get<std::size_t>();
  EXPECT_EQ(got.at(c.at("first")), test::team().framesPerRobot.at(c.at("first")) - n("jumped_clouds"));
  EXPECT_EQ(got.at(c.at("second")), test::team().framesPerRobot.at(c.at("second")) - n("vanished_clouds"));
  // Everything refused is counted.
  const auto& t = j["transport"];
  EXPECT_EQ(t["disconnects"].get<std::size_t>(), n("restarts"));
  EXPECT_EQ(t["reconnects"].get<std::size_t>(), n("restarts"));
  EXPECT_EQ(t["malformed_frames"].get<std::size_t>(), 2 * (n("restarts") + 1));
  EXPECT_EQ(t["unknown_subscription"].get<std::size_t>(), n("restarts") + 1);
  EXPECT_EQ(t["dropped"], 0);
  EXPECT_EQ(j["faults"]["stamp_jumps"].get<std::size_t>(), n("jumped"));
  EXPECT_EQ(j["faults"]["late"], 0);
  EXPECT_EQ(j["faults"]["clock_jumps"], 0);
  EXPECT_EQ(j["robots_joined"], 2);
  EXPECT_LT(j["peak_rss_mb"].get<double>(), 1024.0);
}

TEST(LiveFoxglove, ServerSpeakingNeitherSubprotocolIsAClearError) {
  GHOSTLAB_REQUIRE_NODE_MODULES();
  const LiveRun r = liveAgainstServer("--no-subprotocol", 20);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("the server speaks neither foxglove.sdk.v1 nor foxglove.websocket.v1"), std::string::npos) << r.err;
  EXPECT_EQ(r.report["frames"], 0);
}

TEST(LiveFoxglove, NotAWebSocketUrl) {
  ghostlab::testing::ScratchDir d("live-url");
  const auto r = ghostlab::testing::runGhostlab("live --url http://127.0.0.1:8765 --duration 1", d.path);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("http://127.0.0.1:8765: not a ws:// URL"), std::string::npos) << r.err;
}

}  // namespace
