#pragma once
// Live ROS 2 robots through a Foxglove WebSocket server (foxglove_bridge): a FrameSource fed
// by a FoxgloveClient. Robots are found by topic namespace among the advertised channels (or
// taken from a RosConfig), the clouds, scans, odometry/pose, tf/tf_static, URDF and team
// topics are subscribed, each message is decoded from CDR (io/ros2/CdrMessages) and goes
// through LiveIngest (reorder window, validation, staleness) like the ROS 1 live source.
//   - The client's thread only copies messages into a bounded queue; a worker thread decodes
//     and ingests. Neither blocks next(). A server that floods faster than the ingest fills
//     the queue: then the newest clouds (and scans) are dropped and counted, while poses,
//     tf and descriptions, small and needed to place every later cloud, still queue up to a
//     hard bound (4x the messages, the bytes plus 16 MB) past which they are dropped too.
//   - The server going away keeps the robots; on reconnection (exponential backoff) its new
//     advertisements are subscribed again.
//   - A channel unadvertised mid-stream, a malformed or truncated frame, CDR that does not
//     decode, a message for an unknown subscription: counted (FoxgloveFaults), never fatal.
//   - A server that speaks neither subprotocol: connection().error says so, nothing retries.
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/FrameSource.h"
#include "io/ros/LiveIngest.h"
#include "io/ros/RosTopicMap.h"

namespace ghostlab::io {

struct FoxgloveLiveOptions {
  std::string url;  // ws://HOST:8765
  RosConfig config;
  std::size_t queueMessages = 1024;                 // messages waiting for the worker before clouds are dropped
  std::size_t queueBytes = std::size_t(512) << 20;  // and their bytes
  double minBackoff = 0.1, maxBackoff = 2.0;        // s between reconnection attempts
  /// Called on the worker thread before each queued message is ingested. Tests and
  /// benchmarks hold the worker here to fill the queue the way a flood does.
  std::function<void()> beforeIngest;
};

struct FoxgloveFaults {
  std::size_t received = 0;             // Message Data for our subscriptions
  std::size_t dropped = 0;              // queue full: messages dropped (clouds first)
  std::size_t droppedClouds = 0;        // of which clouds and scans
  std::size_t queuePeak = 0;            // most messages waiting at once
  std::size_t unknownSubscription = 0;  // Message Data for a subscription we do not hold
  std::size_t malformedFrames = 0;      // truncated / bad JSON / bad binary frames
  std::size_t undecodable = 0;          // CDR that does not decode (short, big-endian, ...)
  std::size_t unadvertised = 0;         // subscribed channels the server took away
  std::size_t disconnects = 0, reconnects = 0;
  std::string lastProblem;              // the last of the above, one line
};

struct FoxgloveConnection {
  bool up = false;
  std::string url, subprotocol;
  std::string error;  // fatal: the client gave up (neither subprotocol)
};

class FoxgloveLiveSource : public FrameSource {
 public:
  /// Starts connecting (the server may come later). Throws std::runtime_error for a bad URL.
  explicit FoxgloveLiveSource(FoxgloveLiveOptions options);
  ~FoxgloveLiveSource() override;
  FoxgloveLiveSource(const FoxgloveLiveSource&) = delete;
  FoxgloveLiveSource& operator=(const FoxgloveLiveSource&) = delete;

  std::string name() const override { return "live"; }
  const FoxgloveLiveOptions& options() const;
  const std::vector<Robot>& robots() const override;
  bool next(FrameData& out, PoseSource& how) override;
  bool wakeOnArrival(std::function<void()> wake) override;
  bool holdsFrames() const override;
  bool done() const override;
  void finish(Session& session) override;

  /// Disconnects; what is queued and in the reorder window is still released to next().
  void close();
  std::vector<RobotLiveStatus> status() const;
  std::vector<std::string> notes() const;
  LiveFaults faults() const;
  FoxgloveFaults transportFaults() const;
  FoxgloveConnection connection() const;
  /// Wall-clock seconds.
  static double now();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  mutable std::vector<Robot> robots_;
};

}  // namespace ghostlab::io
