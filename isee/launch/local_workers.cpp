#include "isee/launch/local_workers.hpp"

#include "common/paths.hpp"

namespace isee::launch {

std::vector<std::string> key_flags(const std::string& dir, const std::string& daemon) {
  if (dir.empty()) return {};
  const auto f = [&](const std::string& file) { return (std::filesystem::path(dir) / file).string(); };
  if (daemon == "evosun")
    return {"--curve-secret", f("evosun.key"), "--curve-allow", f("hinton.pub"), "--control-allow", f("operator.pub")};
  if (daemon == "yars") return {"--curve-secret", f("yars.key"), "--curve-allow", f("hinton.pub")};
  return {"--curve-secret", f("hinton.key"), "--server-key", f("evosun.pub"), "--sim-key", f("yars.pub")};
}

void start_local_workers(Supervisor& sup, const LocalWorkers& w) {
  for (unsigned i = 0; i < w.workers; ++i) {
    const std::string sim = "ipc://" + (w.sockets / ("yars-" + std::to_string(i))).string();
    std::vector<std::string> yars{
        sibling_executable("yars").string(), "serve", "--bind", sim, "--robot", w.robot, "--log-level", "warn"};
    for (auto& f : key_flags(w.keys, "yars")) yars.push_back(std::move(f));
    sup.start({"yars-" + std::to_string(i), yars, true, true});
    std::vector<std::string> hinton{sibling_executable("hinton").string(),
                                    "worker",
                                    "--server",
                                    w.server,
                                    "--sim",
                                    sim,
                                    "--id",
                                    w.id_prefix + "/w" + std::to_string(i),
                                    "--capacity",
                                    std::to_string(w.capacity),
                                    "--log-level",
                                    w.log_level == "info" ? "warn" : w.log_level};
    for (auto& f : key_flags(w.keys, "hinton")) hinton.push_back(std::move(f));
    sup.start({"hinton-" + std::to_string(i), hinton, false, true});
  }
}

}  // namespace isee::launch
