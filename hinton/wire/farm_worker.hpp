#pragma once
// The worker side of isee.farm: connect to an evolution server, say Hello, evaluate the tasks it
// leases (continuously: tasks leased while others run join their simulator batches), reconnect with
// back-off when the server goes silent. The evaluation runs on a thread of its own while this
// thread keeps the connection (heartbeats, newly leased tasks, a Hello again when needed): the
// evaluation loop does no I/O of the farm.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "common/curve_keys.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/eval/sim_port.hpp"

namespace hinton::wire {

// Tasks a worker leases at once, unless told otherwise. A worker's share of a generation should fit:
// tasks beyond its capacity start only as others end, and run as a tail while the other workers
// wait (bench_farm's "capacity lever": about +10 % on 2 workers for 140 tasks at 128 against 64). 128
// tasks of two trials (the thesis experiments') fill the episodes a worker runs at once; more would
// wait inside the worker, where no other worker can take them.
inline constexpr unsigned kDefaultCapacity = 128;
static_assert(2 * kDefaultCapacity <= kDefaultMaxConcurrentEpisodes,
              "a default lease of two-trial tasks must fit the worker's concurrent episodes");

struct WorkerOptions {
  std::string server;                         // endpoint of evosun's ROUTER
  std::string worker_id;                      // stable across reconnects
  unsigned capacity = kDefaultCapacity;       // tasks leased and evaluated at once
  std::chrono::milliseconds heartbeat{1000};  // until the server's Welcome says otherwise
  unsigned liveness = 3;
  std::chrono::milliseconds max_backoff{32000};
  std::size_t max_concurrent_episodes = kDefaultMaxConcurrentEpisodes;
  std::size_t in_flight = kDefaultInFlight;                  // batches in flight on a remote simulator (1 = lockstep)
  std::int64_t max_message_bytes = std::int64_t{256} << 20;  // larger server messages drop the connection
  isee::curve::ClientSecurity security;                      // CURVE to the server when enabled
};

struct WorkerStats {
  std::uint64_t tasks = 0;
  std::uint64_t reconnects = 0;
  std::uint64_t errors = 0;
};

class FarmWorker {
 public:
  FarmWorker(WorkerOptions options, SimPort& port);
  ~FarmWorker();

  // Serves until `stop` returns true (polled at least every heartbeat) or the server refuses
  // this worker for good (version mismatch, wrong robot): then throws FarmRefused
  // (server_frame.hpp). A failing simulator throws too, after the tasks it held were answered ABORTED.
  void run(const std::function<bool()>& stop);

  const WorkerStats& stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  WorkerStats stats_;
};

}  // namespace hinton::wire
