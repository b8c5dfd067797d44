#pragma once
// Shared pieces of the isee.sim wire tests: request builders and a server on a free port.
#include <memory>
#include <thread>
#include <vector>

#include "yars/load/robot_loader.hpp"
#include "yars/wire/codec.hpp"
#include "yars/wire/sim_server.hpp"

namespace simtest {

namespace pb = isee::sim::v1;

inline std::shared_ptr<const yars::RobotModel> aibo() {
  static auto model = yars::load_robot("aibo");
  return model;
}

inline pb::Request hello_request(unsigned major = yars::wire::kSimMajor, const char* protocol = "isee.sim") {
  pb::Request r;
  auto* h = r.mutable_hello();
  h->set_protocol(protocol);
  h->set_major(major);
  h->set_minor(7);  // any minor is accepted
  h->set_peer("test");
  return r;
}

inline void add_reset(pb::Request& r, std::uint64_t id, std::uint64_t seed, std::uint32_t max_steps = 0) {
  auto* reset = r.add_commands()->mutable_reset();
  reset->set_episode_id(id);
  reset->set_seed(seed);
  reset->set_max_steps(max_steps);
}

inline void add_step(pb::Request& r, std::uint64_t id, std::uint64_t step, const std::vector<double>& motors) {
  auto* s = r.add_commands()->mutable_step();
  s->set_episode_id(id);
  s->set_step(step);
  for (double m : motors) s->add_motors(m);
}

// A deterministic, gait-like motor pattern for tick n (values inside [-1, 1]).
inline std::vector<double> pattern(std::size_t n_motors, std::uint64_t tick, double phase = 0.0) {
  std::vector<double> m(n_motors);
  for (std::size_t i = 0; i < n_motors; ++i)
    m[i] = 0.4 * std::sin(0.2 * static_cast<double>(tick) + 0.7 * static_cast<double>(i) + phase);
  return m;
}

// A SimServer running on its own thread, bound to a free loopback port (or the given endpoint).
class ServerThread {
 public:
  explicit ServerThread(yars::wire::ServerOptions options = {}) {
    if (options.bind == yars::wire::ServerOptions{}.bind) options.bind = "tcp://127.0.0.1:*";
    server_ = std::make_unique<yars::wire::SimServer>(aibo(), options);
    thread_ = std::thread([this] { server_->run(); });
  }
  ~ServerThread() {
    server_->stop();
    thread_.join();
  }
  const std::string& endpoint() const { return server_->endpoint(); }
  const yars::wire::SimServer& server() const { return *server_; }

 private:
  std::unique_ptr<yars::wire::SimServer> server_;
  std::thread thread_;
};

}  // namespace simtest
