#pragma once
// Live ROS 2 robots through a Foxglove WebSocket server (foxglove_bridge): a FrameSource fed
// by a FoxgloveClient. Robots are found by topic namespace among the advertised channels (or
// taken from a RosConfig), the clouds, scans, odometry/pose, tf/tf_static, URDF and team
// topics are subscribed, each message is decoded from CDR (io/ros2/CdrMessages) and goes
// through LiveIngest (reorder window, validation, staleness) like the ROS 1 live source.
//   - The client's thread only copies messages into a bounded queue (a flood drops the
//     newest and counts them); a worker thread decodes and ingests. Neither blocks next().
//   - The server going away keeps the robots; on reconnection (exponential backoff) its new
//     advertisements are subscribed again.
//   - A channel unadvertised mid-stream, a malformed or truncated frame, CDR that does not
//     decode, a message for an unknown subscription: counted (FoxgloveFaults), never fatal.
//   - A server that speaks neither subprotocol: connection().error says so, nothing retries.
#include <cstddef>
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
  std::size_t queueMessages = 1024;                 // messages waiting for the worker, at most
  std::size_t queueBytes = std::size_t(512) << 20;  // and their bytes, at most
  double minBackoff = 0.1, maxBackoff = 2.0;        // s between reconnection attempts
};

struct FoxgloveFaults {
  std::size_t dropped = 0;              // queue full: messages dropped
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
