// evosun: the evolution server. Holds the populations of a run (ENS3), hands evaluation tasks to
// hinton workers over isee.farm, checkpoints every generation into DIR/run.db.
//   evosun --config FILE --run-dir DIR --bind ENDPOINT [--seed S] [--generations G]
//   evosun --resume DIR --bind ENDPOINT [--generations G]
//   security: --curve-secret KEY --curve-allow WORKERS [--control-allow OPERATORS] (docs/protocols/farm.md)
// The bound endpoint is printed on stdout as "endpoint <ep>" (tcp://host:* picks a free port).
// Exit codes: 0 budget reached or stopped (SIGINT/SIGTERM), 1 bad input or failure, 2 bad usage.
#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <cstdio>

#include "common/app.hpp"
#include "common/curve_keys.hpp"
#include "common/stop_signal.hpp"
#include "evosun/run/session.hpp"
#include "evosun/wire/farm_evaluator.hpp"
#include "evosun/wire/run_control.hpp"

namespace {
std::atomic<bool> g_reload{false};
extern "C" void on_hangup(int) { g_reload.store(true); }
}  // namespace

int main(int argc, char** argv) {
  isee::Program program("evosun", "evosun: ENS3 evolution server of the isee farm");
  auto& app = program.app();
  evosun::NewRunArgs args;
  std::string resume;
  evosun::FarmOptions farm;
  unsigned heartbeat_ms = 1000;
  std::string control = "tcp://127.0.0.1:*";
  double lease_s = 600;
  std::string curve_secret, curve_allow, control_allow;
  app.add_option("--config", args.config, "Experiment file (YAML) of a new run");
  app.add_option("--run-dir", args.run_dir, "Directory of the new run");
  app.add_option("--resume", resume, "Continue the run in this directory")->excludes("--config");
  app.add_option("--seed", args.seed, "Run seed (default: the experiment's)")->check(CLI::NonNegativeNumber);
  app.add_option("--generations", args.generations, "Generation budget")->check(CLI::PositiveNumber);
  app.add_option("--workers", args.workers, "Worker count recorded for the run")->check(CLI::Range(1u, 1024u));
  app.add_option("--bind", farm.bind, "Endpoint for workers: tcp://HOST:PORT, tcp://HOST:*, ipc://PATH")
      ->capture_default_str();
  app.add_option("--control", control, "Operator endpoint for isee status / isee ctl")->capture_default_str();
  app.add_option("--heartbeat-ms", heartbeat_ms, "Heartbeat interval")
      ->check(CLI::Range(10u, 60000u))
      ->capture_default_str();
  app.add_option("--min-workers", farm.min_workers,
                 "Deal out the first generation once this many workers have joined (or after 30 s)")
      ->check(CLI::Range(1u, 1024u))
      ->capture_default_str();
  app.add_option("--liveness", farm.liveness, "Missed heartbeats before a worker is dead")
      ->check(CLI::Range(2u, 100u))
      ->capture_default_str();
  app.add_option("--lease-s", lease_s, "Seconds before a leased task is reissued")
      ->check(CLI::Range(1.0, 1e6))
      ->capture_default_str();
  app.add_option("--max-message-bytes", farm.max_message_bytes,
                 "Largest message a worker may send; a larger one makes ZeroMQ drop that worker")
      ->check(CLI::Range(std::int64_t{256}, std::int64_t{1} << 30))
      ->capture_default_str();
  app.add_option("--curve-secret", curve_secret,
                 "CURVE secret key file of this server (isee keygen): encrypts the farm endpoint");
  app.add_option("--curve-allow", curve_allow,
                 "Worker public keys admitted: a file (one key per line) or a directory of .pub files");
  app.add_option(
      "--control-allow", control_allow,
      "Operator public keys admitted to the control endpoint (needs --curve-secret; else it stays plaintext)");
  program.set_default_action([&] {
    if (resume.empty() && (args.config.empty() || args.run_dir.empty()))
      throw isee::InputError("give --config FILE --run-dir DIR for a new run, or --resume DIR");
    args.command_line = "evosun --config " + args.config + " --run-dir " + args.run_dir;
    // Keys first: a bad key file must not leave a half-created run behind.
    farm.security = isee::curve::load_server_security(curve_secret, curve_allow);
    isee::curve::check_message_limit(farm.max_message_bytes, farm.security.enabled(), "--max-message-bytes");
    if (!control_allow.empty() && curve_secret.empty()) throw isee::InputError("--control-allow needs --curve-secret");
    const auto control_security = isee::curve::load_server_security(control_allow.empty() ? "" : curve_secret,
                                                                    control_allow, "--curve-secret", "--control-allow");
    auto session = resume.empty() ? evosun::start_session(args) : evosun::resume_session(resume, args.generations);
    farm.heartbeat = std::chrono::milliseconds(heartbeat_ms);
    farm.lease = std::chrono::milliseconds(static_cast<long long>(lease_s * 1000));
    farm.run_id = session.store.record().run_id;
    farm.robot = session.experiment.robot;
    evosun::FarmEvaluator evaluator(farm, session.experiment.evaluation);
    std::atomic<int>& stops = isee::stop_signals();  // SIGINT, SIGTERM and the control endpoint's "stop"
    evosun::RunControl ctl(control, session, evaluator, stops, control_security);
    if (farm.security.enabled())
      spdlog::info("CURVE on {}: {} worker key(s) admitted; control endpoint {}", evaluator.endpoint(),
                   farm.security.allowed.size(), control_security.enabled() ? "CURVE too" : "plaintext");
    isee::announce_endpoint("endpoint", evaluator.endpoint());
    isee::announce_endpoint("control", ctl.endpoint());
    spdlog::info("operator control at {} (isee status --server {})", ctl.endpoint(), ctl.endpoint());
    std::signal(SIGHUP, on_hangup);  // edit the experiment file, then kill -HUP: reload
    evosun::SessionHooks hooks;
    hooks.poll = [&] { ctl.poll(); };
    hooks.at_boundary = [&] {
      if (g_reload.exchange(false)) ctl.request_reload();
      ctl.at_boundary();
    };
    hooks.on_generation = [&](const evosun::RunProgress& p) { ctl.on_generation(p); };
    const int rc = evosun::drive_session(session, evaluator, stops, "workers at " + evaluator.endpoint(), hooks);
    const auto& c = evaluator.counters();  // the ledger's account of the run (tests read it)
    spdlog::info("ledger: {} results, {} duplicates, {} stale, {} reissued, {} worker deaths, {} malformed", c.results,
                 c.duplicates, c.stale, c.reissued, c.worker_deaths, c.malformed);
    return rc;
  });
  return program.run(argc, argv);
}
