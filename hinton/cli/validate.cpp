// hinton validate: checks a network file and summarises it, or lists every problem.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <string>

#include "common/paths.hpp"
#include "hinton/cli/commands.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/io/network_error.hpp"

namespace hinton::cli {
namespace {

int validate(const std::string& file) {
  const auto path = isee::resolve_data_file(file);
  NetSpec spec;
  try {
    spec = load_net_file(path);
  } catch (const NetworkError& e) {
    for (const auto& problem : e.problems()) spdlog::error("{}: {}", e.source(), problem);
    spdlog::error("{}: {} problem(s); the network is not valid", e.source(), e.problems().size());
    return isee::kExitFailure;
  }
  std::size_t count[3] = {0, 0, 0};
  for (const Neuron& n : spec.neurons) ++count[static_cast<int>(n.role)];
  std::printf("ok: %zu neurons (%zu/%zu/%zu), %zu synapses\n", spec.neurons.size(), count[0], count[1], count[2],
              spec.synapses.size());
  return std::fflush(stdout) == 0 ? isee::kExitOk : isee::kExitFailure;
}

}  // namespace

void add_validate_command(isee::Program& program) {
  auto file = std::make_shared<std::string>();
  CLI::App* cmd = program.add_command(
      "validate", "Check a network file; prints \"ok: N neurons (inputs/hidden/outputs), M synapses\"",
      [file] { return validate(*file); });
  cmd->add_option("--net", *file, "Network JSON file")->required();
}

}  // namespace hinton::cli
