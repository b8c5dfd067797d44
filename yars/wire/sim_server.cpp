#include "yars/wire/sim_server.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <zmq.hpp>
#include <zmq_addon.hpp>

#include "common/transport.hpp"

namespace yars::wire {

namespace {

isee::transport::ServerSocketOptions socket_options(const ServerOptions& options) {
  isee::transport::ServerSocketOptions so;
  so.bind = options.bind;
  so.max_message_bytes = options.max_message_bytes;
  so.security = options.security;
  so.domain = "sim";
  so.limit_name = "the simulator's message limit";
  return so;
}

}  // namespace

// The transport's ZMTP heartbeats reap dead TCP peers; the service keeps its own idle timeout.
struct SimServer::Sockets : isee::transport::ServerSocket {
  using ServerSocket::ServerSocket;
};

SimServer::SimServer(std::shared_ptr<const RobotModel> model, const ServerOptions& options)
    : sockets_(std::make_unique<Sockets>(socket_options(options))),
      service_(std::move(model), options.threads, options.limits, options.realtime) {
  endpoint_ = sockets_->endpoint();
}

SimServer::~SimServer() = default;

void SimServer::run(const std::function<bool()>& also_stop) {
  auto& s = sockets_->socket();
  std::vector<SimService::Incoming> batch;
  std::vector<std::vector<zmq::message_t>> envelopes;  // routing frames (+ empty delimiter for REQ)
  auto last_reap = std::chrono::steady_clock::now();
  bool busy = false;  // the last round had requests: more are likely waiting, look without a poll
  while (!stop_.load() && !(also_stop && also_stop())) {
    if (!busy) isee::transport::wait_readable(s, std::chrono::milliseconds(100));  // a signal too: the loop sees stop_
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
    // Each reply goes out as soon as its group of requests is stepped (SimService::handle_each), so
    // a client with several requests in flight gets the first back while the next is stepped.
    busy = !batch.empty();
    if (!batch.empty())
      service_.handle_each(batch, [&](std::size_t i, const std::string& reply) {
        try {
          for (auto& f : envelopes[i]) s.send(f, zmq::send_flags::sndmore);
          s.send(zmq::buffer(reply), zmq::send_flags::none);
        } catch (const zmq::error_t& e) {  // the client went away (EHOSTUNREACH): drop the reply
          spdlog::debug("reply dropped: {}", e.what());
        }
      });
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
