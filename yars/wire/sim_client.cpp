#include "yars/wire/sim_client.hpp"

#include <fmt/format.h>

#include <zmq.hpp>

#include "common/transport.hpp"
#include "yars/wire/codec.hpp"

namespace yars::wire {

struct SimClient::Socket {
  zmq::context_t context{1};
  zmq::socket_t dealer;
};

isee::sim::v1::Hello make_hello(const std::string& peer) {
  isee::sim::v1::Hello h;
  h.set_protocol(kSimProtocol);
  h.set_major(kSimMajor);
  h.set_minor(kSimMinor);
  h.set_peer(peer);
  return h;
}

SimClient::SimClient(const std::string& endpoint, std::chrono::milliseconds timeout, const std::string& peer,
                     const isee::curve::ClientSecurity& security)
    : socket_(std::make_unique<Socket>()), timeout_(timeout) {
  socket_->dealer =
      isee::transport::connect_client(socket_->context, zmq::socket_type::dealer, endpoint, kMaxReplyBytes, security);
  isee::sim::v1::Request req;
  *req.mutable_hello() = make_hello(peer);
  isee::sim::v1::Reply reply;
  try {
    reply = call(req);
  } catch (const SimClientError& e) {
    if (!security.enabled()) throw;
    // A CURVE server answers a refused client with silence: say what to check.
    throw SimClientError(std::string(e.what()) + " (CURVE: is this the simulator's key, and ours in its allowlist?)");
  }
  if (!reply.has_welcome()) throw SimClientError("simulator at " + endpoint + " answered Hello without a Welcome");
  welcome_ = reply.welcome();
}

SimClient::~SimClient() = default;

std::string SimClient::call_raw(const std::string& payload) {
  auto& s = socket_->dealer;
  s.send(zmq::buffer(payload), zmq::send_flags::none);
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  while (!isee::transport::wait_readable(s, std::chrono::milliseconds(50))) {
    if (std::chrono::steady_clock::now() > deadline)
      throw SimClientError(fmt::format("no reply from the simulator within {} ms", timeout_.count()));
    if (interrupted_ && interrupted_()) throw SimClientError("interrupted while waiting for the simulator");
  }
  zmq::message_t msg;
  (void)s.recv(msg, zmq::recv_flags::none);
  return msg.to_string();
}

isee::sim::v1::Reply SimClient::call(isee::sim::v1::Request& request) { return receive(send(request)); }

std::uint64_t SimClient::send(isee::sim::v1::Request& request) {
  const std::uint64_t id = next_request_id_++;
  request.set_request_id(id);
  // Serialised straight into the message: no string to copy from.
  zmq::message_t msg(request.ByteSizeLong());
  request.SerializeWithCachedSizesToArray(static_cast<std::uint8_t*>(msg.data()));
  socket_->dealer.send(msg, zmq::send_flags::none);
  expected_[id] = request.commands_size();
  return id;
}

isee::sim::v1::Reply SimClient::receive(std::uint64_t id) {
  const auto wanted = expected_.find(id);
  if (wanted == expected_.end()) throw SimClientError(fmt::format("request {} is not in flight", id));
  const int commands = wanted->second;
  expected_.erase(wanted);
  auto checked = [&](isee::sim::v1::Reply reply) {
    if (reply.has_error())
      throw SimClientError(fmt::format("simulator refused the request: {} ({})", reply.error().text(),
                                       isee::sim::v1::ErrorCode_Name(reply.error().code())));
    if (reply.results_size() != commands)
      throw SimClientError(fmt::format("simulator answered {} of {} commands", reply.results_size(), commands));
    return reply;
  };
  if (auto early = arrived_.find(id); early != arrived_.end()) {
    auto reply = std::move(early->second);
    arrived_.erase(early);
    return checked(std::move(reply));
  }
  auto& s = socket_->dealer;
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0)
      throw SimClientError(fmt::format("no reply from the simulator within {} ms", timeout_.count()));
    // With several requests in flight the reply is often there already: take it without a poll.
    zmq::message_t msg;
    if (!s.recv(msg, zmq::recv_flags::dontwait)) {
      if (!isee::transport::wait_readable(s, std::min(left, std::chrono::milliseconds(50)))) {
        if (interrupted_ && interrupted_()) throw SimClientError("interrupted while waiting for the simulator");
        continue;
      }
      (void)s.recv(msg, zmq::recv_flags::none);
    }
    isee::sim::v1::Reply reply;
    if (!reply.ParseFromArray(msg.data(), static_cast<int>(msg.size())))
      throw SimClientError("the simulator sent an unparsable reply");
    if (reply.request_id() == id) return checked(std::move(reply));
    // Another request in flight: kept for its receive. A late answer to a timed-out one: dropped.
    if (expected_.count(reply.request_id()) != 0) arrived_.emplace(reply.request_id(), std::move(reply));
  }
}

}  // namespace yars::wire
