#include "isee/launch/local_workers.hpp"

#include <sched.h>

#include <thread>

#include "common/paths.hpp"

namespace isee::launch {

std::size_t local_in_flight(unsigned workers, unsigned cores) {
  return cores > 0 && workers >= cores ? 1 : hinton::kDefaultInFlight;
}

std::vector<std::string> key_flags(const std::string& dir, const std::string& daemon, bool remote_sim) {
  if (dir.empty()) return {};
  const auto f = [&](const std::string& file) { return (std::filesystem::path(dir) / file).string(); };
  if (daemon == "evosun")
    return {"--curve-secret", f("evosun.key"), "--curve-allow", f("hinton.pub"), "--control-allow", f("operator.pub")};
  if (daemon == "yars") return {"--curve-secret", f("yars.key"), "--curve-allow", f("hinton.pub")};
  if (!remote_sim) return {"--curve-secret", f("hinton.key"), "--server-key", f("evosun.pub")};
  return {"--curve-secret", f("hinton.key"), "--server-key", f("evosun.pub"), "--sim-key", f("yars.pub")};
}

std::vector<ChildSpec> local_worker_children(const LocalWorkers& w, unsigned cores) {
  const std::size_t in_flight = w.in_flight > 0 ? w.in_flight : local_in_flight(w.workers, cores);
  std::vector<ChildSpec> children;
  for (unsigned i = 0; i < w.workers; ++i) {
    std::vector<std::string> hinton{sibling_executable("hinton").string(),
                                    "worker",
                                    "--server",
                                    w.server,
                                    "--id",
                                    w.id_prefix + "/w" + std::to_string(i),
                                    "--capacity",
                                    std::to_string(w.capacity),
                                    "--log-level",
                                    w.log_level == "info" ? "warn" : w.log_level};
    if (w.simulator_processes) {
      const std::string sim = "ipc://" + (w.sockets / ("yars-" + std::to_string(i))).string();
      std::vector<std::string> yars{
          sibling_executable("yars").string(), "serve", "--bind", sim, "--robot", w.robot, "--log-level", "warn"};
      for (auto& f : key_flags(w.keys, "yars")) yars.push_back(std::move(f));
      children.push_back({"yars-" + std::to_string(i), yars, true, true});
      hinton.insert(hinton.end(), {"--sim", sim, "--in-flight", std::to_string(in_flight)});
    } else {
      // One stepping thread: the workers are the parallelism, as lanes are in process.
      hinton.insert(hinton.end(), {"--robot", w.robot, "--threads", "1"});
    }
    for (auto& f : key_flags(w.keys, "hinton", w.simulator_processes)) hinton.push_back(std::move(f));
    children.push_back({"hinton-" + std::to_string(i), hinton, false, true});
  }
  return children;
}

unsigned usable_cores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(CPU_COUNT(&set));
  return std::thread::hardware_concurrency();
}

void start_local_workers(Supervisor& sup, const LocalWorkers& w) {
  for (auto& child : local_worker_children(w, usable_cores())) sup.start(std::move(child));
}

}  // namespace isee::launch
