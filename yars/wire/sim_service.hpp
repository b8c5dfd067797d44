#pragma once
// The transport-free heart of `yars serve`: sessions (one per connection), their episodes, and the
// execution of a set of requests. Requests are processed in groups of different connections, in
// arrival order: commands of different episodes run concurrently on the thread pool, commands of
// one episode in order, and each group is answered as soon as it is done (handle_each).
// Sockets live in sim_server.cpp; tests drive this class directly as well. The stages of a call,
// one file each: admit (sim_admit.cpp: Hello, limits, commands grouped by episode), execute
// (sim_execute.cpp: Reset, Step and Close of one episode on a pool thread), then closed episodes
// are dropped (sim_service.cpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "proto/sim.pb.h"
#include "yars/core/episode.hpp"
#include "yars/core/thread_pool.hpp"

namespace yars::wire {

struct ServiceLimits {
  unsigned max_episodes = 4096;            // open episodes per connection
  unsigned max_commands = 4096;            // commands per request
  std::chrono::seconds idle_timeout{600};  // a silent connection's episodes are dropped after this
};

struct ServiceStats {
  std::uint64_t requests = 0;
  std::uint64_t steps = 0;
  std::uint64_t errors = 0;
};

class SimService {
 public:
  SimService(std::shared_ptr<const RobotModel> model, unsigned threads, ServiceLimits limits = {},
             bool realtime = false);

  // One incoming request: the session key (ZeroMQ routing id) and the raw payload frame.
  struct Incoming {
    std::string session;
    std::string payload;
    std::string refusal;  // non-empty: answer MALFORMED with this text (e.g. a bad frame layout)
  };

  // Parses and executes every request; returns one serialised Reply per request, same order.
  std::vector<std::string> handle(const std::vector<Incoming>& requests);

  // The same, answering each request through answer(index, serialised reply) as soon as it is
  // done: the requests run in groups, in arrival order, each group as many requests of different
  // connections as keep the threads busy (a group's commands run concurrently; one thread takes
  // one request at a time, and a connection's requests in flight are taken one at a time).
  using Answer = std::function<void(std::size_t, const std::string&)>;
  void handle_each(const std::vector<Incoming>& requests, const Answer& answer);
  unsigned threads() const { return std::max(1u, pool_.size()); }

  // The same for already-parsed requests (tests).
  std::vector<isee::sim::v1::Reply> handle_parsed(const std::vector<std::string>& sessions,
                                                  const std::vector<isee::sim::v1::Request>& requests);

  // Drops sessions silent for longer than the idle timeout; returns how many.
  std::size_t reap_idle(std::chrono::steady_clock::time_point now);

  const RobotDescription& robot() const { return robot_; }
  const ServiceStats& stats() const { return stats_; }
  std::size_t session_count() const { return sessions_.size(); }
  std::size_t episode_count() const;

 private:
  struct Slot {
    std::unique_ptr<Episode> episode;
    std::chrono::steady_clock::time_point started;  // wall clock at reset (realtime pacing)
  };
  struct Session {
    bool greeted = false;
    std::unordered_map<std::uint64_t, Slot> episodes;
    std::chrono::steady_clock::time_point last_seen;
  };
  // All commands of one episode within one call, in arrival order.
  struct Job {
    std::uint64_t episode_id = 0;
    Session* session = nullptr;
    Slot* slot = nullptr;                               // null: the episode is not open
    std::vector<std::pair<std::size_t, int>> commands;  // (request index, command index)
  };
  struct Tally {
    std::atomic<std::uint64_t> steps{0}, errors{0};
  };

  // Answers Hellos and requests that cannot run (with an error reply or result), opens the slots
  // of new episodes, and groups the remaining commands by episode.
  std::vector<Job> admit(const std::vector<std::string>& keys, const std::vector<isee::sim::v1::Request>& requests,
                         std::vector<isee::sim::v1::Reply>& replies);
  void welcome(isee::sim::v1::Reply& reply) const;
  // Runs a job's commands in order (on a pool thread: touches only its own slot and results).
  void execute(const Job& job, const std::vector<isee::sim::v1::Request>& requests,
               std::vector<isee::sim::v1::Reply>& replies, Tally& tally) const;

  std::shared_ptr<const RobotModel> model_;
  RobotDescription robot_;
  yars::ThreadPool pool_;
  ServiceLimits limits_;
  bool realtime_;
  std::unordered_map<std::string, Session> sessions_;
  ServiceStats stats_;
};

}  // namespace yars::wire
