#pragma once
// What a --worker case gets: a fresh ROUTER bound for it, the worker under test started against it
// (and stopped after the case), and the tasks it sends: a real network and a short EvalSpec.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "conformance/farm/child_process.hpp"
#include "conformance/farm/farm_case.hpp"
#include "conformance/farm/messages.hpp"

namespace farmconf {

using Ms = std::chrono::milliseconds;

struct WorkerOptions {
  std::vector<std::string> command;  // the worker's command line; "{endpoint}" is substituted
  std::string bind = "tcp://127.0.0.1:*";
  Ms timeout{10000};                  // longest wait for one message (the worker's start included)
  isee::net::v1::Network network;     // the controller the tasks carry
  std::string fitness_channel = "x";  // observable of the tasks' fitness term
  unsigned steps = 50;                // ticks per trial of an ordinary task
};

// The built-in controller for the Aibo: a reflex of the right fore leg (rf1.angle -> rf1.cmd through
// a hidden neuron, rf2/rf3 held by their own angles), small but moving.
isee::net::v1::Network aibo_reflex_network();

struct Incoming {
  fpb::WorkerMessage message;
  std::chrono::steady_clock::time_point at;
};

class WorkerContext {
 public:
  WorkerContext(const WorkerOptions& options, zmq::context_t& zmq);
  ~WorkerContext();

  const WorkerOptions& options() const { return options_; }
  const std::string& endpoint() const { return endpoint_; }
  ChildProcess& child() { return *child_; }

  // The next message of the worker within `wait` (nullopt if none). Fails the case on unparsable
  // bytes, a wrong frame layout or a worker process that exited. Once welcomed, a Heartbeat is
  // sent whenever the server side has been quiet for the announced interval (unless !heartbeating).
  std::optional<Incoming> receive(Ms wait);
  std::vector<Incoming> collect(Ms duration);

  // The worker's first message, which must be a Hello; the worker is then addressed by its routing id.
  fpb::Hello expect_hello();
  void welcome(unsigned heartbeat_ms = 250, unsigned liveness = 3);
  // expect_hello() + welcome().
  fpb::Hello greet(unsigned heartbeat_ms = 250, unsigned liveness = 3);

  void send(const fpb::ServerMessage& m);
  void send(const fpb::Task& t);  // as a ServerMessage
  void send_frames(const std::vector<std::string>& frames);

  fpb::Task task(std::uint64_t id, std::uint64_t seed, unsigned steps = 0, std::uint32_t attempt = 1) const;
  // Waits for the Result of `task_id` (keeping others in results()); fails after `wait`.
  fpb::Result await_result(std::uint64_t task_id, Ms wait);
  std::vector<fpb::Result>& results() { return results_; }

  // "; the worker exited with status 1, last stderr: ..." when it is gone, else "".
  std::string worker_state();

  bool heartbeating = true;
  // While set, a worker that exits ends receive() with nullopt instead of failing the case.
  bool exit_expected = false;
  Ms heartbeat() const { return heartbeat_; }

 private:
  const WorkerOptions& options_;
  zmq::socket_t router_;
  std::string endpoint_;
  std::unique_ptr<ChildProcess> child_;
  std::string routing_;
  bool welcomed_ = false;
  Ms heartbeat_{1000};
  std::chrono::steady_clock::time_point last_sent_;
  std::vector<fpb::Result> results_;
};

using WorkerCase = FarmCase<WorkerContext>;

std::vector<WorkerCase> worker_cases();

}  // namespace farmconf
