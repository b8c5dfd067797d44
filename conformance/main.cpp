// yars-conformance: checks that a simulator speaks isee.sim/1 (docs/protocols/sim-conformance.md).
// Exit codes: 0 every Required case passed, 1 a Required case failed or bad input, 2 bad command line.
#include <cstdio>

#include "common/app.hpp"
#include "conformance/catalog.hpp"
#include "conformance/runner.hpp"

int main(int argc, char** argv) {
  isee::Program program("yars-conformance",
                        "yars-conformance: run the isee.sim/1 conformance cases against a simulator");
  conformance::RunOptions options;
  std::vector<std::string> names;
  bool list = false;
  bool json = false;
  int timeout_ms = 5000;
  auto& app = program.app();
  auto* endpoint = app.add_option("--endpoint", options.endpoint, "Simulator endpoint, e.g. tcp://127.0.0.1:5555");
  app.add_option("--case", names, "Run only this case (repeatable); --list shows the names");
  app.add_flag("--list", list, "List the cases with their level and exit")->excludes(endpoint);
  app.add_flag("--json", json, "Print the results as JSON instead of text lines");
  app.add_option("--timeout-ms", timeout_ms, "Longest wait for one reply")
      ->check(CLI::Range(10, 600000))
      ->capture_default_str();
  program.set_default_action([&] {
    const auto cases = conformance::select_cases(conformance::all_cases(), names);
    if (list) {
      std::fputs(conformance::format_list(cases).c_str(), stdout);
      return isee::kExitOk;
    }
    if (options.endpoint.empty()) throw isee::InputError("--endpoint is required (or --list)");
    options.timeout = std::chrono::milliseconds(timeout_ms);
    const auto results = conformance::run_cases(cases, options);
    const auto out = json ? conformance::format_json(options.endpoint, results) : conformance::format_text(results);
    std::fputs(out.c_str(), stdout);
    return conformance::exit_status(results);
  });
  return program.run(argc, argv);
}
