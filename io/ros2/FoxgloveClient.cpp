// Compiled as C++17 (see io/CMakeLists.txt): websocketpp 0.8.2 is not valid C++20.
#include "io/ros2/FoxgloveClient.h"

#define ASIO_STANDALONE
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace ghostlab::io::ros2 {

using Client = websocketpp::client<websocketpp::config::asio_client>;

struct FoxgloveClient::Impl {
  std::string url;
  FoxgloveClientEvents ev;
  FoxgloveClientOptions opt;
  Client client;
  std::thread thread;
  std::unique_ptr<asio::steady_timer> retry;
  websocketpp::connection_hdl hdl;
  std::atomic<bool> up{false}, stopping{false};
  std::atomic<std::size_t> connections{0};
  double backoff = 0;

  void connect() {
    if (stopping) return;
    websocketpp::lib::error_code ec;
    Client::connection_ptr con = client.get_connection(url, ec);
    if (ec) {
      scheduleRetry("cannot connect to " + url + " (" + ec.message() + ")");
      return;
    }
    for (const std::string& p : foxgloveSubprotocols()) con->add_subprotocol(p, ec);
    hdl = con->get_handle();
    client.connect(con);
  }

  void scheduleRetry(const std::string& why) {
    const bool was = up.exchange(false);
    if (stopping) return;  // our own close, or a fatal refusal: nothing to report or retry
    if (was && ev.disconnected) ev.disconnected(why);
    backoff = backoff <= 0 ? opt.minBackoff : std::min(opt.maxBackoff, backoff * 2);
    retry->expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(backoff)));
    retry->async_wait([this](const asio::error_code& e) {
      if (!e) connect();
    });
  }

  void onOpen(websocketpp::connection_hdl h) {
    Client::connection_ptr con = client.get_con_from_hdl(h);
    // websocketpp 0.8.2's client does not record the server's choice: read the header.
    std::string sub = con->get_response_header("Sec-WebSocket-Protocol");
    if (sub.empty()) sub = con->get_subprotocol();
    const auto& ours = foxgloveSubprotocols();
    if (std::find(ours.begin(), ours.end(), sub) == ours.end()) {
      stopping = true;
      websocketpp::lib::error_code ec;
      client.close(h, websocketpp::close::status::protocol_error, "no foxglove subprotocol", ec);
      if (ev.fatal)
        ev.fatal(url + ": the server speaks neither foxglove.sdk.v1 nor foxglove.websocket.v1 (it chose " +
                 (sub.empty() ? std::string("no subprotocol") : "'" + sub + "'") + ")");
      return;
    }
    backoff = 0;
    ++connections;
    up = true;
    if (ev.connected) ev.connected(sub);
  }

  void onMessage(websocketpp::connection_hdl, Client::message_ptr msg) {
    try {
      const std::string& payload = msg->get_payload();
      if (msg->get_opcode() == websocketpp::frame::opcode::text) {
        FoxgloveServerText t = parseFoxgloveText(payload);
        switch (t.op) {
          case FoxgloveServerText::Op::Advertise:
            if (ev.advertised) ev.advertised(t.channels);
            break;
          case FoxgloveServerText::Op::Unadvertise:
            if (ev.unadvertised) ev.unadvertised(t.channelIds);
            break;
          case FoxgloveServerText::Op::Status:
            if (t.statusLevel >= 2 && ev.problem) ev.problem(url + ": server error: " + t.statusMessage);
            break;
          default:
            break;
        }
      } else {
        FoxgloveMessageData d;
        if (parseFoxgloveBinary(reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size(), d) && ev.message)
          ev.message(d);
      }
    } catch (const FoxgloveProtocolError& e) {
      if (ev.problem) ev.problem(url + ": " + e.what());
    }
  }
};

FoxgloveClient::FoxgloveClient(const std::string& url, FoxgloveClientEvents events, FoxgloveClientOptions options)
    : impl_(std::make_unique<Impl>()) {
  if (url.rfind("ws://", 0) != 0) throw std::runtime_error(url + ": not a ws:// URL (a Foxglove bridge is ws://HOST:8765)");
  Impl& d = *impl_;
  d.url = url;
  d.ev = std::move(events);
  d.opt = options;
  d.client.clear_access_channels(websocketpp::log::alevel::all);
  d.client.clear_error_channels(websocketpp::log::elevel::all);
  d.client.init_asio();
  d.client.start_perpetual();  // keep running between reconnection attempts
  d.client.set_max_message_size(options.maxMessageBytes);
  d.retry = std::make_unique<asio::steady_timer>(d.client.get_io_service());
  d.client.set_open_handler([&d](websocketpp::connection_hdl h) { d.onOpen(h); });
  d.client.set_message_handler([&d](websocketpp::connection_hdl h, Client::message_ptr m) { d.onMessage(h, m); });
  d.client.set_fail_handler([&d](websocketpp::connection_hdl h) {
    Client::connection_ptr con = d.client.get_con_from_hdl(h);
    d.scheduleRetry("cannot connect to " + d.url + " (" + con->get_ec().message() + ")");
  });
  d.client.set_close_handler([&d](websocketpp::connection_hdl h) {
    Client::connection_ptr con = d.client.get_con_from_hdl(h);
    d.scheduleRetry(d.url + " closed the connection (" + con->get_remote_close_reason() + ")");
  });
  d.client.get_io_service().post([&d] { d.connect(); });
  d.thread = std::thread([&d] {
    try {
      d.client.run();
    } catch (const std::exception& e) {
      if (d.ev.fatal) d.ev.fatal(d.url + ": " + e.what());
    }
  });
}

FoxgloveClient::~FoxgloveClient() { stop(); }

void FoxgloveClient::send(const std::string& text) {
  Impl& d = *impl_;
  d.client.get_io_service().post([&d, text] {
    if (!d.up) return;
    websocketpp::lib::error_code ec;
    d.client.send(d.hdl, text, websocketpp::frame::opcode::text, ec);
  });
}

void FoxgloveClient::stop() {
  Impl& d = *impl_;
  if (!d.thread.joinable()) return;
  d.client.get_io_service().post([&d] {
    d.stopping = true;
    d.retry->cancel();
    websocketpp::lib::error_code ec;
    if (d.up) d.client.close(d.hdl, websocketpp::close::status::going_away, "ghostlab stops", ec);
    d.client.stop_perpetual();
  });
  // Give a clean close a moment, then stop the loop whatever the server does.
  for (int i = 0; i < 50 && d.up; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  d.client.stop();
  d.thread.join();
  d.up = false;
}

bool FoxgloveClient::connected() const { return impl_->up; }
std::size_t FoxgloveClient::reconnects() const {
  const std::size_t n = impl_->connections;
  return n > 0 ? n - 1 : 0;
}

}  // namespace ghostlab::io::ros2
