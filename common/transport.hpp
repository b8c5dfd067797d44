#pragma once
// The ZeroMQ plumbing every daemon shares, written once: a poll that lets a signal through, the
// server socket (ROUTER or REP: limits, transport heartbeats, CURVE behind its ZAP guard, bound)
// and the client socket (DEALER or REQ: limit, CURVE, connected). The protocols themselves (what
// is sent) stay with their daemons.
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>
#include <zmq.hpp>

#include "common/curve_guard.hpp"
#include "common/curve_keys.hpp"

namespace isee::transport {

// zmq::poll over `items` for at most `wait`; a signal (EINTR) counts as "nothing ready" so the
// caller's loop sees its stop flag. Returns the number of ready items.
int poll(std::span<zmq::pollitem_t> items, std::chrono::milliseconds wait);
// True when `socket` has a message to read within `wait` (false on a timeout or a signal).
bool wait_readable(zmq::socket_t& socket, std::chrono::milliseconds wait);
// Every frame of the next message (waits for it): for peers that must judge the frame count.
std::vector<std::string> receive_frames(zmq::socket_t& socket);

struct ServerSocketOptions {
  zmq::socket_type type = zmq::socket_type::router;
  std::string bind;                              // e.g. tcp://127.0.0.1:* (the port is then chosen)
  std::int64_t max_message_bytes = 1 << 20;      // larger messages make ZeroMQ drop the peer
  curve::ServerSecurity security;                // CURVE + allowlist when enabled, else plaintext
  std::string domain;                            // ZAP domain: "farm", "sim", "control"
  std::string limit_name = "the message limit";  // names max_message_bytes in its error
};

// A bound server socket in its own context. A ROUTER gets mandatory routing (a reply to a peer
// that left fails instead of vanishing) and ZMTP heartbeats (dead TCP peers are reaped even when
// the application is busy). The CURVE guard is declared before the socket, so it outlives it.
class ServerSocket {
 public:
  explicit ServerSocket(const ServerSocketOptions& options);
  zmq::socket_t& socket() { return socket_; }
  zmq::context_t& context() { return context_; }
  const std::string& endpoint() const { return endpoint_; }  // the bound address, port resolved

 private:
  zmq::context_t context_{1};
  std::unique_ptr<curve::CurveGuard> guard_;
  zmq::socket_t socket_;
  std::string endpoint_;
};

// A connected client socket of `context`: linger 0 (a stopped client never blocks on unsent
// messages), the reply size limit, CURVE when `security` is enabled.
zmq::socket_t connect_client(zmq::context_t& context, zmq::socket_type type, const std::string& endpoint,
                             std::int64_t max_message_bytes, const curve::ClientSecurity& security = {});

}  // namespace isee::transport
