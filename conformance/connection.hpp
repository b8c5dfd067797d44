#pragma once
// One client connection to the simulator under test, as raw as the cases need: any frame layout,
// request-level errors returned (not thrown), every protocol violation of the reply reported as a
// CaseFailure naming what was wrong.
#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "proto/sim.pb.h"

namespace conformance {

// The simulator did something the case does not accept; the text is the case's FAIL reason.
class CaseFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class SocketKind { Dealer, Req };

class Connection {
 public:
  Connection(zmq::context_t& context, const std::string& endpoint, std::chrono::milliseconds timeout,
             SocketKind kind = SocketKind::Dealer);

  // Sends the request with the next request_id and waits for its Reply; fails on timeout, an
  // unparsable reply or a reply with another request_id. Request-level errors are returned.
  isee::sim::v1::Reply exchange(isee::sim::v1::Request& request);

  // Sends without waiting (pipelining; DEALER only) and receives the next reply, whichever it is.
  std::uint64_t send(isee::sim::v1::Request& request);
  isee::sim::v1::Reply receive();

  // Sends arbitrary frames (garbage, wrong layouts) and parses the one-frame reply.
  isee::sim::v1::Reply exchange_frames(const std::vector<std::string>& frames);

  // The commands of `request` must all be answered (no request-level error, one Result each).
  std::vector<isee::sim::v1::Result> results(isee::sim::v1::Request& request);
  // A request of one command that must be answered with an Observation.
  isee::sim::v1::Observation observation(isee::sim::v1::Request& request);
  // A request of one command that must be answered with a per-command Error.
  isee::sim::v1::Error command_error(isee::sim::v1::Request& request);
  // A request that must be refused as a whole (Reply.error, no results).
  isee::sim::v1::Error request_error(isee::sim::v1::Request& request);

  // Hello with the given fields; returns the Reply (Welcome or refusal).
  isee::sim::v1::Reply hello(const std::string& protocol, unsigned major, unsigned minor);
  // A correct Hello that must be answered with a Welcome.
  isee::sim::v1::Welcome greet();

 private:
  std::string receive_frame();

  zmq::socket_t socket_;
  std::chrono::milliseconds timeout_;
  std::uint64_t next_request_id_ = 1;
};

// Names of a code and a result for failure texts: "UNKNOWN_EPISODE", "observation step 3", ...
std::string code_name(isee::sim::v1::ErrorCode code);
std::string describe(const isee::sim::v1::Result& result);

}  // namespace conformance
