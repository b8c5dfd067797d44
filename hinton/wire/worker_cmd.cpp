// `hinton worker --server ENDPOINT [--sim ENDPOINT] [--capacity N] [--id ID] [--threads N]`
//   with CURVE: --curve-secret KEY (this worker's pair) --server-key EVOSUN.pub [--sim-key YARS.pub]
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <atomic>
#include <thread>

#include "common/stop_signal.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "hinton/sim/remote_sim_port.hpp"
#include "hinton/wire/farm_worker.hpp"
#include "hinton/wire/server_frame.hpp"
#include "hinton/wire/worker_cmd.hpp"
#include "yars/load/robot_loader.hpp"

namespace hinton::wire {
namespace {

struct WorkerArgs {
  WorkerOptions options;
  std::string sim;
  std::string robot = "aibo";
  unsigned threads = 1;
  std::string curve_secret, server_key, sim_key;
  isee::curve::ClientSecurity sim_security;
};

std::string default_worker_id() {
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  return std::string(host) + "/" + std::to_string(::getpid());
}

}  // namespace

void add_worker_command(isee::Program& program) {
  auto args = std::make_shared<WorkerArgs>();
  auto* cmd =
      program.add_command("worker", "Evaluate tasks of an evolution server (isee.farm) against a simulator", [args] {
        (void)isee::stop_signals();  // SIGINT, SIGTERM: finish the batch's ticks, say Goodbye
        if (args->options.worker_id.empty()) args->options.worker_id = default_worker_id();
        if (!args->curve_secret.empty() && args->server_key.empty() && args->sim_key.empty())
          throw isee::InputError(
              "--curve-secret is used with --server-key (evosun's public key) or --sim-key (yars's)");
        args->options.security = isee::curve::load_client_security(args->server_key, args->curve_secret);
        args->sim_security = isee::curve::load_client_security(args->sim_key, args->curve_secret, "--sim-key");
        if (!args->sim_key.empty() && args->sim.empty())
          throw isee::InputError("--sim-key needs --sim (a remote simulator)");
        auto backoff = std::chrono::milliseconds(500);
        while (!isee::stop_requested()) {
          try {
            std::unique_ptr<SimPort> port;
            if (args->sim.empty()) {
              port = std::make_unique<LocalSimPort>(yars::load_robot(args->robot), args->threads);
              spdlog::info("worker {}: yars in process ({}), {} thread(s)", args->options.worker_id, args->robot,
                           args->threads);
            } else {
              auto remote = std::make_unique<RemoteSimPort>(args->sim, std::chrono::seconds(10),
                                                            "hinton " + args->options.worker_id, args->sim_security);
              remote->set_interrupt([] { return isee::stop_requested(); });
              port = std::move(remote);
              spdlog::info("worker {}: simulator {} ({}), {}", args->options.worker_id, args->sim, port->layout().robot,
                           args->options.in_flight == 1
                               ? std::string("lockstep (1 batch in flight)")
                               : std::to_string(args->options.in_flight) + " batches in flight");
            }
            FarmWorker worker(args->options, *port);
            worker.run([] { return isee::stop_requested(); });
            spdlog::info("worker {} stopped after {} tasks", args->options.worker_id, worker.stats().tasks);
            return isee::kExitOk;
          } catch (const yars::wire::SimClientError& e) {
            if (isee::stop_requested()) break;
            spdlog::warn("simulator {}: {}; retrying in {} ms", args->sim, e.what(), backoff.count());
          } catch (const FarmRefused&) {
            throw;  // for good: a restart would be refused again
          } catch (const std::runtime_error& e) {
            if (isee::stop_requested()) break;
            spdlog::warn("{}; restarting in {} ms", e.what(), backoff.count());
          }
          for (int i = 0; i < backoff.count() / 50 && !isee::stop_requested(); ++i)
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
          backoff = std::min(backoff * 2, std::chrono::milliseconds(8000));
        }
        return isee::kExitOk;
      });
  cmd->add_option("--server", args->options.server, "Endpoint of the evolution server (evosun)")->required();
  cmd->add_option("--sim", args->sim, "Endpoint of a simulator speaking isee.sim (default: yars in process)");
  cmd->add_option("--robot", args->robot, "Robot of the in-process simulator")->capture_default_str();
  cmd->add_option("--capacity", args->options.capacity, "Tasks evaluated at once (their episodes share batches)")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
  cmd->add_option("--in-flight", args->options.in_flight,
                  "Batches kept in flight on a remote simulator (--sim): more hide a slower wire; 1 = lockstep")
      ->check(CLI::Range(std::size_t{1}, std::size_t{64}))
      ->capture_default_str();
  cmd->add_option("--id", args->options.worker_id, "Worker id, stable across restarts (default host/pid)");
  cmd->add_option(
      "--curve-secret", args->curve_secret,
      "This worker's CURVE secret key file (isee keygen); its public key must be in the servers' allowlists");
  cmd->add_option("--server-key", args->server_key, "evosun's CURVE public key file: connect to --server with CURVE");
  cmd->add_option("--sim-key", args->sim_key, "The simulator's CURVE public key file: connect to --sim with CURVE");
  cmd->add_option("--threads", args->threads, "Stepping threads of the in-process simulator")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
}

}  // namespace hinton::wire
