#include "conformance/connection.hpp"
#include "common/transport.hpp"

#include <fmt/format.h>

namespace conformance {

namespace pb = isee::sim::v1;

std::string code_name(pb::ErrorCode code) {
  const std::string& name = pb::ErrorCode_Name(code);
  return name.empty() ? fmt::format("error code {}", static_cast<int>(code)) : name;
}

std::string describe(const pb::Result& result) {
  if (result.has_observation())
    return fmt::format("an observation (episode {}, step {}, status {})", result.observation().episode_id(),
                       result.observation().step(), pb::EpisodeStatus_Name(result.observation().status()));
  if (result.has_error()) return fmt::format("error {} '{}'", code_name(result.error().code()), result.error().text());
  return "an empty Result";
}

Connection::Connection(zmq::context_t& context, const std::string& endpoint, std::chrono::milliseconds timeout,
                       SocketKind kind)
    : socket_(context, kind == SocketKind::Dealer ? zmq::socket_type::dealer : zmq::socket_type::req),
      timeout_(timeout) {
  socket_.set(zmq::sockopt::linger, 0);
  try {
    socket_.connect(endpoint);
  } catch (const zmq::error_t& e) {
    throw CaseFailure(fmt::format("cannot connect to '{}': {}", endpoint, e.what()));
  }
}

std::string Connection::receive_frame() {
  const auto deadline = std::chrono::steady_clock::now() + timeout_;
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) throw CaseFailure(fmt::format("no reply within {} ms", timeout_.count()));
    if (isee::transport::wait_readable(socket_, left)) break;
  }
  auto frames = isee::transport::receive_frames(socket_);
  if (frames.size() != 1)
    throw CaseFailure(fmt::format("reply has {} frames, isee.sim replies carry exactly one (sim.md 2)", frames.size()));
  return std::move(frames.front());
}

std::uint64_t Connection::send(pb::Request& request) {
  const std::uint64_t id = next_request_id_++;
  request.set_request_id(id);
  socket_.send(zmq::buffer(request.SerializeAsString()), zmq::send_flags::none);
  return id;
}

pb::Reply Connection::receive() {
  const std::string frame = receive_frame();
  pb::Reply reply;
  if (!reply.ParseFromString(frame)) throw CaseFailure(fmt::format("unparsable reply of {} bytes", frame.size()));
  return reply;
}

pb::Reply Connection::exchange(pb::Request& request) {
  const std::uint64_t id = send(request);
  pb::Reply reply = receive();
  if (reply.request_id() != id)
    throw CaseFailure(
        fmt::format("reply carries request_id {}, the request had {} (it must be echoed)", reply.request_id(), id));
  return reply;
}

pb::Reply Connection::exchange_frames(const std::vector<std::string>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i)
    socket_.send(zmq::buffer(frames[i]), i + 1 < frames.size() ? zmq::send_flags::sndmore : zmq::send_flags::none);
  return receive();
}

std::vector<pb::Result> Connection::results(pb::Request& request) {
  const pb::Reply reply = exchange(request);
  if (reply.has_error())
    throw CaseFailure(fmt::format("request of {} command(s) refused as a whole: {} '{}'", request.commands_size(),
                                  code_name(reply.error().code()), reply.error().text()));
  if (reply.results_size() != request.commands_size())
    throw CaseFailure(fmt::format("{} results for {} commands (one per command, sim.md 3.3)", reply.results_size(),
                                  request.commands_size()));
  return {reply.results().begin(), reply.results().end()};
}

pb::Observation Connection::observation(pb::Request& request) {
  const auto r = results(request);
  if (!r.front().has_observation())
    throw CaseFailure(fmt::format("expected an observation, got {}", describe(r.front())));
  return r.front().observation();
}

pb::Error Connection::command_error(pb::Request& request) {
  const auto r = results(request);
  if (!r.front().has_error()) throw CaseFailure(fmt::format("expected an error, got {}", describe(r.front())));
  return r.front().error();
}

pb::Error Connection::request_error(pb::Request& request) {
  const pb::Reply reply = exchange(request);
  if (!reply.has_error())
    throw CaseFailure(fmt::format("expected a request-level Reply.error, got {} result(s){}", reply.results_size(),
                                  reply.has_welcome() ? " and a Welcome" : ""));
  if (reply.results_size() != 0)
    throw CaseFailure(fmt::format("a refused request carries {} results, expected none", reply.results_size()));
  return reply.error();
}

pb::Reply Connection::hello(const std::string& protocol, unsigned major, unsigned minor) {
  pb::Request request;
  auto* h = request.mutable_hello();
  h->set_protocol(protocol);
  h->set_major(major);
  h->set_minor(minor);
  h->set_peer("yars-conformance");
  return exchange(request);
}

pb::Welcome Connection::greet() {
  const pb::Reply reply = hello("isee.sim", 1, 0);
  if (reply.has_error())
    throw CaseFailure(
        fmt::format("Hello isee.sim 1.0 refused: {} '{}'", code_name(reply.error().code()), reply.error().text()));
  if (!reply.has_welcome()) throw CaseFailure("Hello isee.sim 1.0 answered without a Welcome");
  return reply.welcome();
}

}  // namespace conformance
