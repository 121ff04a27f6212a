#pragma once
// A Foxglove WebSocket protocol client (websocketpp over standalone asio, one thread of its
// own): connects to ws://HOST:PORT offering both subprotocol names, reports the server's
// channels and messages through callbacks (called on the client's thread), and reconnects
// with exponential backoff when the connection drops or cannot be made. A server that picks
// neither subprotocol is a fatal error (no retry: it never will). Built as C++17
// (websocketpp 0.8.2 does not compile as C++20): this header stays plain.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "io/ros2/FoxgloveProtocol.h"

namespace ghostlab::io::ros2 {

struct FoxgloveClientEvents {
  std::function<void(const std::string& subprotocol)> connected;
  std::function<void(const std::string& why)> disconnected;
  std::function<void(const std::vector<FoxgloveChannel>&)> advertised;
  std::function<void(const std::vector<std::uint32_t>&)> unadvertised;
  std::function<void(const FoxgloveMessageData&)> message;
  std::function<void(const std::string& what)> problem;  // a malformed frame, a server error status
  std::function<void(const std::string& what)> fatal;    // neither subprotocol: the client stops
};

struct FoxgloveClientOptions {
  double minBackoff = 0.1, maxBackoff = 2.0;  // s between reconnection attempts
  std::size_t maxMessageBytes = std::size_t(1) << 30;
};

class FoxgloveClient {
 public:
  /// Starts connecting at once. Throws std::runtime_error for a URL that is not ws://.
  FoxgloveClient(const std::string& url, FoxgloveClientEvents events, FoxgloveClientOptions options = {});
  ~FoxgloveClient();
  FoxgloveClient(const FoxgloveClient&) = delete;
  FoxgloveClient& operator=(const FoxgloveClient&) = delete;

  /// Sends a text frame (thread-safe); dropped when not connected.
  void send(const std::string& text);
  /// Stops reconnecting, closes the connection and joins the thread. Idempotent.
  void stop();
  bool connected() const;
  /// Connections made after the first.
  std::size_t reconnects() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ghostlab::io::ros2
