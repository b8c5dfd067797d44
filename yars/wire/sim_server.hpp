#pragma once
// `yars serve`: a ZeroMQ ROUTER socket in front of a SimService. Single-threaded socket loop;
// stepping runs on the service's thread pool. Accepts DEALER clients ([id][payload]) and REQ
// clients ([id][empty][payload]).
#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "common/curve_keys.hpp"
#include "yars/wire/sim_service.hpp"

namespace yars::wire {

struct ServerOptions {
  std::string bind = "tcp://127.0.0.1:5555";  // tcp://host:port, tcp://host:* (any free port), ipc://path
  unsigned threads = 1;                       // stepping threads
  bool realtime = false;                      // pace ticks to the wall clock (125 Hz)
  std::int64_t max_message_bytes = 64 << 20;  // larger messages make ZeroMQ drop the connection
  ServiceLimits limits;
  isee::curve::ServerSecurity security;  // CURVE + allowlist when enabled, else plaintext
};

class SimServer {
 public:
  SimServer(std::shared_ptr<const RobotModel> model, const ServerOptions& options);
  ~SimServer();

  // The endpoint actually bound (the port filled in for tcp://host:*).
  const std::string& endpoint() const { return endpoint_; }

  // Serves until stop() is called (from any thread or a signal handler).
  // Serves until stop() or until `also_stop` (polled at least every 100 ms) returns true.
  void run(const std::function<bool()>& also_stop = {});
  void stop() { stop_.store(true); }

  const SimService& service() const { return service_; }

 private:
  struct Sockets;
  std::unique_ptr<Sockets> sockets_;
  SimService service_;
  std::string endpoint_;
  std::atomic<bool> stop_{false};
};

}  // namespace yars::wire
