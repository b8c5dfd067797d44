#pragma once
// The worker side of a farm on this machine, shared by isee run (with evosun) and isee tune (with
// its own farm server): hinton workers connected to a server, each with yars in its process or,
// as on a cluster, with a yars simulator process of its own; supervised (restarted when they die).
#include <filesystem>
#include <string>
#include <vector>

#include "hinton/wire/farm_worker.hpp"
#include "isee/launch/supervisor.hpp"

namespace isee::launch {

struct LocalWorkers {
  std::string server;  // the farm server's endpoint
  std::string robot;
  unsigned workers = 1;
  unsigned capacity = hinton::wire::kDefaultCapacity;  // tasks per worker at once
  std::string id_prefix;                               // worker ids are <prefix>/w<i>
  std::string log_level = "warn";
  std::string keys;               // CURVE key directory of the farm, empty = plaintext
  std::filesystem::path sockets;  // where the simulators' ipc sockets go
  // Each worker's simulator a process of its own (yars serve, over ipc) rather than yars inside
  // the worker. Inside, a worker steps its episodes on its own thread and nothing crosses a wire:
  // faster on one machine (docs/performance.md, "Simulators inside the workers").
  bool simulator_processes = false;
  std::size_t in_flight = 0;  // with simulator processes: batches in flight on each; 0 = local_in_flight()
};

// The batches in flight that suit `workers` local workers on `cores` cores (0: unknown). Keeping
// several in flight lets a worker's network step overlap its simulator's physics, which pays only
// while a core would otherwise idle. Once the workers fill the cores, the other workers fill that
// time, and every extra batch is one more message a tick: lockstep (1) is then the fastest
// (docs/performance.md, "in flight").
std::size_t local_in_flight(unsigned workers, unsigned cores);

// The cores this process may run on (taskset, a container's cpuset), which may be fewer than the
// machine has; what start_local_workers passes to local_in_flight.
unsigned usable_cores();

// The CURVE flags of one daemon ("evosun", "yars", "hinton") of a farm keyed in `dir`; none
// without keys. A hinton without a simulator process (`remote_sim` false) gets no simulator key.
std::vector<std::string> key_flags(const std::string& dir, const std::string& daemon, bool remote_sim = true);

// The processes of the local workers, in start order: per worker its simulator process (if any),
// then its hinton. `cores` as for local_in_flight.
std::vector<ChildSpec> local_worker_children(const LocalWorkers& w, unsigned cores);

// Starts the workers and their simulators under `sup`.
void start_local_workers(Supervisor& sup, const LocalWorkers& w);

}  // namespace isee::launch
