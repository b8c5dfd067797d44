// farm-conformance: checks that an evolution server or a worker speaks isee.farm/1
// (docs/protocols/farm-conformance.md).
//   farm-conformance --server ENDPOINT [--control ENDPOINT]          acts as a worker
//   farm-conformance --worker [--bind EP] -- COMMAND ... {endpoint} ...  acts as a server
// Exit codes: 0 every Required case passed, 1 a Required case failed or bad input, 2 bad command line.
#include <cstdio>

#include "common/app.hpp"
#include "common/paths.hpp"
#include "conformance/farm/runner.hpp"
#include "conformance/runner.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/io/net_proto.hpp"

int main(int argc, char** argv) {
  isee::Program program("farm-conformance",
                        "farm-conformance: run the isee.farm/1 conformance cases against an evolution server "
                        "(--server) or a worker (--worker -- COMMAND)");
  farmconf::ServerOptions server;
  farmconf::WorkerOptions worker;
  std::vector<std::string> names;
  bool worker_mode = false, list = false, json = false;
  int timeout_ms = 0;
  std::string net_file;
  auto& app = program.app();
  auto* server_opt =
      app.add_option("--server", server.endpoint, "Act as a worker against the evolution server at ENDPOINT");
  app.add_flag("--worker", worker_mode, "Act as a server against the worker COMMAND (after --)")->excludes(server_opt);
  app.add_option("--control", server.control, "--server: the server's isee.control endpoint, to check its ledger");
  app.add_option("--robot", server.robot, "--server: the robot this worker claims to drive")->capture_default_str();
  app.add_option("--bind", worker.bind, "--worker: endpoint each case binds; \"{endpoint}\" in COMMAND becomes it")
      ->capture_default_str();
  app.add_option("--net", net_file, "--worker: network file (JSON) the tasks carry (default: a built-in Aibo reflex)");
  app.add_option("--fitness-channel", worker.fitness_channel, "--worker: observable of the tasks' fitness term")
      ->capture_default_str();
  app.add_option("--steps", worker.steps, "--worker: ticks of an ordinary task")
      ->check(CLI::Range(1u, 100000u))
      ->capture_default_str();
  app.add_option("command", worker.command, "--worker: the worker's command line, after --");
  // One name per --case, so a "--" after it still starts the worker's command.
  app.add_option("--case", names, "Run only this case (repeatable); --list shows the names")->allow_extra_args(false);
  app.add_flag("--list", list, "List the cases (of --worker if given, else of --server) and exit");
  app.add_flag("--json", json, "Print the results as JSON instead of text lines");
  app.add_option("--timeout-ms", timeout_ms, "Longest wait for one reply (default 5000 --server, 10000 --worker)")
      ->check(CLI::Range(10, 600000));
  program.set_default_action([&] {
    if (list) {
      const auto out = worker_mode ? farmconf::format_list(farmconf::select_cases(farmconf::worker_cases(), names))
                                   : farmconf::format_list(farmconf::select_cases(farmconf::server_cases(), names));
      std::fputs(out.c_str(), stdout);
      return isee::kExitOk;
    }
    std::vector<conformance::CaseResult> results;
    std::string target;
    if (worker_mode) {
      if (worker.command.empty()) throw isee::InputError("--worker needs the worker's command after --");
      if (timeout_ms > 0) worker.timeout = std::chrono::milliseconds(timeout_ms);
      worker.network = net_file.empty() ? farmconf::aibo_reflex_network()
                                        : hinton::to_proto(hinton::load_net_file(isee::resolve_data_file(net_file)));
      const auto cases = farmconf::select_cases(farmconf::worker_cases(), names);
      results = farmconf::run_cases(cases, worker);
      target = worker.command.front();
    } else {
      if (server.endpoint.empty()) throw isee::InputError("give --server ENDPOINT or --worker -- COMMAND (or --list)");
      if (!worker.command.empty()) throw isee::InputError("a command after -- needs --worker");
      if (timeout_ms > 0) server.timeout = std::chrono::milliseconds(timeout_ms);
      const auto cases = farmconf::select_cases(farmconf::server_cases(), names);
      results = farmconf::run_cases(cases, server);
      target = server.endpoint;
    }
    const auto out = json ? conformance::format_json(target, results) : conformance::format_text(results);
    std::fputs(out.c_str(), stdout);
    return conformance::exit_status(results);
  });
  return program.run(argc, argv);
}
