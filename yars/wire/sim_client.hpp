#pragma once
// Client side of isee.sim over ZeroMQ: a DEALER that says Hello and then exchanges batched
// requests, in lockstep (call) or with several in flight (send, then receive), so that the
// network and the client's own work overlap the simulator's physics. Used by hinton, the tests
// and the benchmarks.
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include "common/curve_keys.hpp"
#include "proto/sim.pb.h"

namespace yars::wire {

// The largest reply a client accepts; a larger one makes ZeroMQ drop the connection (and the
// call time out). Replies hold at most max_commands observations, far below this.
inline constexpr std::int64_t kMaxReplyBytes = std::int64_t{256} << 20;

// The simulator did not answer in time, answered garbage or refused the whole request.
class SimClientError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class SimClient {
 public:
  // Connects and performs the Hello; throws SimClientError with the simulator's reason on refusal.
  // With `security` enabled it connects as a CURVE client (a refused key looks like a timeout:
  // a CURVE server does not answer clients it refuses).
  explicit SimClient(const std::string& endpoint, std::chrono::milliseconds timeout = std::chrono::seconds(30),
                     const std::string& peer = "yars-client", const isee::curve::ClientSecurity& security = {});
  ~SimClient();
  SimClient(const SimClient&) = delete;
  SimClient& operator=(const SimClient&) = delete;

  const isee::sim::v1::Welcome& welcome() const { return welcome_; }

  // Sends the request (request_id is filled in) and waits for its reply: receive(send(request)).
  isee::sim::v1::Reply call(isee::sim::v1::Request& request);

  // Sends the request (request_id is filled in) without waiting; returns its id for receive.
  std::uint64_t send(isee::sim::v1::Request& request);
  // Waits for the reply to a sent request. Replies to other requests in flight that arrive first
  // are kept for their own receive; replies to requests no longer awaited (timed out) are
  // discarded. Throws SimClientError on timeout, on an unparsable reply or when the reply carries
  // a request-level error or the wrong number of results.
  isee::sim::v1::Reply receive(std::uint64_t request_id);
  std::size_t in_flight() const { return expected_.size(); }

  // Sends raw bytes and returns the raw reply (conformance tests send malformed frames).
  std::string call_raw(const std::string& payload);

  // Polled while waiting for a reply; when it returns true the call throws SimClientError, so a
  // stopping process does not wait out the timeout.
  void set_interrupt(std::function<bool()> interrupted) { interrupted_ = std::move(interrupted); }

 private:
  struct Socket;
  std::unique_ptr<Socket> socket_;
  std::chrono::milliseconds timeout_;
  std::uint64_t next_request_id_ = 1;
  std::map<std::uint64_t, int> expected_;                  // request id -> commands, for requests in flight
  std::map<std::uint64_t, isee::sim::v1::Reply> arrived_;  // replies that came before their receive
  isee::sim::v1::Welcome welcome_;
  std::function<bool()> interrupted_;
};

// A Hello with this library's protocol name and version.
isee::sim::v1::Hello make_hello(const std::string& peer);

}  // namespace yars::wire
