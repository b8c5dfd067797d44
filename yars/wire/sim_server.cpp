#include "yars/wire/sim_server.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/curve_guard.hpp"

namespace yars::wire {

struct SimServer::Sockets {
  zmq::context_t context{1};
  std::unique_ptr<isee::curve::CurveGuard> guard;  // outlives the router (see curve_guard.hpp)
  zmq::socket_t router{context, zmq::socket_type::router};
};

SimServer::SimServer(std::shared_ptr<const RobotModel> model, const ServerOptions& options)
    : sockets_(std::make_unique<Sockets>()),
      service_(std::move(model), options.threads, options.limits, options.realtime) {
  auto& s = sockets_->router;
  s.set(zmq::sockopt::linger, 0);
  s.set(zmq::sockopt::maxmsgsize, options.max_message_bytes);
  // Reap dead TCP peers at the transport level too (the application keeps its own idle timeout).
  s.set(zmq::sockopt::heartbeat_ivl, 1000);
  s.set(zmq::sockopt::heartbeat_timeout, 3000);
  s.set(zmq::sockopt::router_mandatory, 1);
  isee::curve::check_message_limit(options.max_message_bytes, options.security.enabled(),
                                   "the simulator's message limit");
  if (options.security.enabled())
    sockets_->guard = std::make_unique<isee::curve::CurveGuard>(sockets_->context, s, options.security, "sim");
  s.bind(options.bind);
  endpoint_ = s.get(zmq::sockopt::last_endpoint);
}

SimServer::~SimServer() = default;

void SimServer::run() {
  auto& s = sockets_->router;
  std::vector<SimService::Incoming> batch;
  std::vector<std::vector<zmq::message_t>> envelopes;  // routing frames (+ empty delimiter for REQ)
  auto last_reap = std::chrono::steady_clock::now();
  while (!stop_.load()) {
    zmq::pollitem_t item{s.handle(), 0, ZMQ_POLLIN, 0};
    try {
      zmq::poll(&item, 1, std::chrono::milliseconds(100));
    } catch (const zmq::error_t& e) {
      if (e.num() == EINTR) continue;  // a signal: the loop condition sees stop_
      throw;
    }
    batch.clear();
    envelopes.clear();
    // Drain everything that is waiting: requests of all clients are executed together.
    for (;;) {
      std::vector<zmq::message_t> frames;
      zmq::recv_result_t ok;
      try {
        ok = zmq::recv_multipart(s, std::back_inserter(frames), zmq::recv_flags::dontwait);
      } catch (const zmq::error_t& e) {
        spdlog::warn("receive failed: {}", e.what());
        break;
      }
      if (!ok) break;
      if (frames.size() < 2) continue;  // a ROUTER always prefixes the routing id; nothing to answer
      std::vector<zmq::message_t> envelope;
      std::string payload, refusal;
      const std::string session = frames[0].to_string();
      if (frames.size() == 2) {  // DEALER
        envelope.push_back(std::move(frames[0]));
        payload = frames[1].to_string();
      } else if (frames.size() == 3 && frames[1].size() == 0) {  // REQ
        envelope.push_back(std::move(frames[0]));
        envelope.push_back(std::move(frames[1]));
        payload = frames[2].to_string();
      } else {
        envelope.push_back(std::move(frames[0]));
        refusal = fmt::format("a request is one payload frame (after an empty delimiter for REQ), got {} frames",
                              frames.size() - 1);
        spdlog::warn("request with {} frames refused", frames.size());
      }
      batch.push_back({session, std::move(payload), std::move(refusal)});
      envelopes.push_back(std::move(envelope));
      if (batch.size() >= 1024) break;
    }
    if (!batch.empty()) {
      auto replies = service_.handle(batch);
      for (std::size_t i = 0; i < replies.size(); ++i) {
        try {
          for (auto& f : envelopes[i]) s.send(f, zmq::send_flags::sndmore);
          s.send(zmq::buffer(replies[i]), zmq::send_flags::none);
        } catch (const zmq::error_t& e) {  // the client went away (EHOSTUNREACH): drop the reply
          spdlog::debug("reply dropped: {}", e.what());
        }
      }
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last_reap > std::chrono::seconds(10)) {
      if (auto n = service_.reap_idle(now); n > 0) spdlog::info("dropped {} idle connection(s)", n);
      last_reap = now;
    }
  }
  spdlog::info("stopped after {} requests, {} steps, {} errors", service_.stats().requests, service_.stats().steps,
               service_.stats().errors);
}

}  // namespace yars::wire
