#pragma once
// One DEALER connection to the evolution server under test, acting as a worker (farm-conformance
// --server). Heartbeats on its own while a case waits, keeps the tasks it is sent, and says
// Goodbye when it goes away so its leased tasks are reissued at once for the next case.
#include <chrono>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <zmq.hpp>

#include "conformance/farm/farm_case.hpp"
#include "conformance/farm/messages.hpp"

namespace farmconf {

using Ms = std::chrono::milliseconds;

class WorkerLink {
 public:
  WorkerLink(zmq::context_t& context, const std::string& endpoint, Ms timeout, std::string worker_id,
             std::string robot);
  ~WorkerLink();
  WorkerLink(const WorkerLink&) = delete;
  WorkerLink& operator=(const WorkerLink&) = delete;

  const std::string& worker_id() const { return worker_id_; }
  const fpb::Welcome& welcome() const { return welcome_; }
  Ms heartbeat() const;   // announced by the Welcome (1000 ms before it)
  Ms dead_after() const;  // heartbeat * liveness
  Ms timeout() const { return timeout_; }

  void send(const fpb::WorkerMessage& m);
  void send_frames(const std::vector<std::string>& frames);

  // The next message within `wait` (nullopt if none); an unparsable one fails the case. While
  // `heartbeating`, a Heartbeat is sent whenever this link has been quiet for heartbeat().
  std::optional<fpb::ServerMessage> receive(Ms wait);
  // Everything the server sends within `duration`; tasks are also kept in tasks().
  std::vector<fpb::ServerMessage> collect(Ms duration);
  // The first message that is not a Heartbeat or Task (tasks are kept), within `wait`.
  std::optional<fpb::ServerMessage> reply(Ms wait);

  // Hello (protocol, major, minor as given) and the reply to it: Welcome or Error.
  fpb::ServerMessage hello(const std::string& protocol, unsigned major, unsigned minor, unsigned capacity = 1);
  // A correct Hello that must be answered with a Welcome.
  const fpb::Welcome& greet(unsigned capacity = 1);
  // The next task (kept ones first) within `wait`; an Error while waiting fails the case.
  fpb::Task next_task(Ms wait);
  // Answers a task with an OK result.
  void answer(const fpb::Task& task, double fitness = 0.0);
  void goodbye(const std::string& reason);

  bool heartbeating = true;
  std::deque<fpb::Task>& tasks() { return tasks_; }
  // Receive times of every message (for gap measurements).
  const std::vector<std::chrono::steady_clock::time_point>& heard() const { return heard_; }

 private:
  zmq::socket_t socket_;
  Ms timeout_;
  std::string worker_id_;
  std::string robot_;
  fpb::Welcome welcome_;
  bool greeted_ = false;
  bool said_goodbye_ = false;
  std::chrono::steady_clock::time_point last_sent_;
  std::deque<fpb::Task> tasks_;
  std::vector<std::chrono::steady_clock::time_point> heard_;
};

}  // namespace farmconf
