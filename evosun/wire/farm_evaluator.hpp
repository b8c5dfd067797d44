#pragma once
// FarmEvaluator: the server side of isee.farm, the socket adapter around the TaskLedger. Binds a
// ROUTER; workers connect, say Hello with an id of their own and their capacity, and lease tasks.
// The ledger (pending -> leased -> done, evosun/run/task_ledger.hpp) reissues the tasks of dead or
// silent workers and of expired leases; the first valid result of a task wins, duplicates and
// stale results are dropped and counted. Results depend only on the tasks, so a run is the same
// with 1 or N workers and whatever order results arrive in.
#include <chrono>
#include <memory>
#include <string>

#include "common/curve_keys.hpp"
#include "evosun/run/task_ledger.hpp"

namespace evosun {

struct FarmOptions {
  std::string bind = "tcp://127.0.0.1:*";
  std::string run_id;
  std::string robot = "aibo";  // workers must drive this robot
  std::chrono::milliseconds heartbeat{1000};
  unsigned liveness = 3;                      // silent for heartbeat * liveness = dead
  std::chrono::milliseconds lease{600000};    // a leased task is reissued after this
  unsigned max_attempts = 5;                  // a task failing this often stops the run
  std::int64_t max_message_bytes = 64 << 20;  // larger messages make ZeroMQ drop the worker
  isee::curve::ServerSecurity security;       // CURVE + allowlist when enabled, else plaintext
  // The first generation is dealt out once this many workers have joined, or after
  // min_workers_wait with those there are: a farm started together shares generation 0 instead of
  // its first worker taking all of it. Results do not depend on it.
  unsigned min_workers = 1;
  std::chrono::milliseconds min_workers_wait{30000};
};

struct WorkerInfo {
  std::string id;
  std::string host;  // peer address (TCP), else "local"
  unsigned capacity = 0;
  std::size_t leased = 0;
  double silent_s = 0;
  std::uint64_t results = 0;
};

struct FarmCounters {
  std::uint64_t results = 0, duplicates = 0, stale = 0, reissued = 0, worker_deaths = 0, malformed = 0;
};

class FarmEvaluator final : public RunEvaluator {
 public:
  FarmEvaluator(FarmOptions options, hinton::EvalSpec spec);
  ~FarmEvaluator() override;

  const std::string& endpoint() const;

  using RunEvaluator::evaluate;
  std::vector<TaskOutcome> evaluate(std::span<const EvalTask> tasks, const StopCheck& stop) override;
  std::vector<RunEvent> drain_events() override;
  std::string progress_note() const override;

  void set_spec(hinton::EvalSpec spec);
  // While paused no task is handed out; tasks in flight finish and are accepted.
  void set_paused(bool paused);
  bool paused() const;
  // Serves workers (hello, heartbeats) for `duration` without tasks, e.g. between generations.
  void serve_idle(std::chrono::milliseconds duration);
  // Runs `work` on a thread of its own while this one serves the workers, as serve_idle.
  void while_idle(const std::function<void()>& work) override;

  std::vector<WorkerInfo> workers() const;
  FarmCounters counters() const;

  // The socket loop's code without the socket, for fuzz targets and tests: load_offline loads a
  // generation's tasks as evaluate() does; handle_offline handles one received message (the
  // frames after the routing id) and deals pending tasks, returning every reply (routing id,
  // serialised ServerMessage) instead of sending it; done_offline counts finished tasks.
  void load_offline(std::span<const EvalTask> tasks);
  std::vector<std::pair<std::string, std::string>> handle_offline(const std::string& routing,
                                                                  const std::vector<std::string>& frames);
  std::size_t done_offline() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace evosun
