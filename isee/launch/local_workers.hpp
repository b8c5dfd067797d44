#pragma once
// The worker side of a farm on this machine, shared by isee run (with evosun) and isee tune (with
// its own farm server): per worker a yars simulator and a hinton worker connected to a server,
// supervised (restarted when they die).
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
  std::size_t in_flight = 0;      // batches each worker keeps in flight on its simulator; 0 = local_in_flight()
};

// The batches in flight that suit `workers` local workers on `cores` cores (0: unknown). Keeping
// several in flight lets a worker's network step overlap its simulator's physics, which pays only
// while a core would otherwise idle. Once the workers fill the cores, the other workers fill that
// time, and every extra batch is one more message a tick: lockstep (1) is then the fastest
// (docs/performance.md, "in flight").
std::size_t local_in_flight(unsigned workers, unsigned cores);

// The CURVE flags of one daemon ("evosun", "yars", "hinton") of a farm keyed in `dir`; none
// without keys.
std::vector<std::string> key_flags(const std::string& dir, const std::string& daemon);

// The processes of the local workers, in start order: per worker its simulator, then its hinton.
// `cores` as for local_in_flight.
std::vector<ChildSpec> local_worker_children(const LocalWorkers& w, unsigned cores);

// Starts the workers and their simulators under `sup`.
void start_local_workers(Supervisor& sup, const LocalWorkers& w);

}  // namespace isee::launch
