// hinton run-net: steps a network N times and prints every neuron's output per step as CSV.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "common/paths.hpp"
#include "hinton/cli/commands.hpp"
#include "hinton/core/compiled_net.hpp"
#include "hinton/core/net_state.hpp"
#include "hinton/core/step.hpp"
#include "hinton/io/inputs_csv.hpp"
#include "hinton/io/net_json.hpp"

namespace hinton::cli {
namespace {

struct RunNetOptions {
  std::string net;
  long long steps = 0;
  std::string inputs;
  bool csv = true;
};

void write_or_throw(std::FILE* out, const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), out) != text.size()) {
    throw std::runtime_error("cannot write to stdout");
  }
}

int run_net(const RunNetOptions& options) {
  const auto net_path = isee::resolve_data_file(options.net);
  const CompiledNet net = compile(load_net_file(net_path));
  const auto n_steps = static_cast<std::size_t>(options.steps);
  std::vector<std::vector<double>> rows;
  if (!options.inputs.empty()) {
    rows = load_input_rows(isee::resolve_data_file(options.inputs), net.n_input());
    if (rows.size() > n_steps) {
      spdlog::warn("{}: {} input rows for {} steps; rows after step {} are ignored", options.inputs, rows.size(),
                   n_steps, n_steps);
    }
  }
  spdlog::debug("{}: {} neurons ({}/{}/{}), {} synapses, {} weights", net_path.string(), net.n_neuron(), net.n_input(),
                net.n_hidden(), net.n_output(), net.n_synapse(),
                net.representation() == Representation::Sparse ? "sparse" : "dense");

  std::string line = "step";
  for (std::size_t p : net.positions_by_id()) line += "," + std::to_string(net.id_at(p));
  write_or_throw(stdout, line + "\n");

  NetState state(net);
  const std::vector<double> zeros(net.n_input(), 0.0);  // missing rows mean all inputs 0
  char cell[32];
  for (std::size_t t = 0; t < n_steps; ++t) {
    step(net, state, t < rows.size() ? std::span<const double>(rows[t]) : std::span<const double>(zeros));
    line = std::to_string(t + 1);
    for (std::size_t p : net.positions_by_id()) {
      std::snprintf(cell, sizeof cell, ",%.17g", state.outputs()[static_cast<Eigen::Index>(p)]);
      line += cell;
    }
    line += '\n';
    write_or_throw(stdout, line);
  }
  if (std::fflush(stdout) != 0) throw std::runtime_error("cannot write to stdout");
  return isee::kExitOk;
}

}  // namespace

void add_run_net_command(isee::Program& program) {
  auto options = std::make_shared<RunNetOptions>();
  CLI::App* cmd =
      program.add_command("run-net",
                          "Step a network N times from the zero state and print, per step, the output of every neuron "
                          "(CSV: step,<ids ascending>)",
                          [options] { return run_net(*options); });
  cmd->add_option("--net", options->net, "Network JSON file (docs/protocols/network.md)")->required();
  cmd->add_option("--steps", options->steps, "Number of updates N")
      ->required()
      ->check(CLI::Range(0LL, 1'000'000'000LL));
  cmd->add_option("--inputs", options->inputs,
                  "CSV without header: row t = input values of step t, one column per INPUT neuron "
                  "in ascending id order; missing rows mean 0");
  cmd->add_flag("--csv", options->csv, "CSV output (the default and only format)");
}

}  // namespace hinton::cli
