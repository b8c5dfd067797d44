// hinton net-dot: the network as Graphviz DOT on stdout, optionally rendered to SVG.
#include "hinton/io/net_dot.hpp"

#include <cstdio>
#include <memory>
#include <string>

#include "common/paths.hpp"
#include "hinton/cli/commands.hpp"
#include "hinton/io/net_json.hpp"

namespace hinton::cli {
namespace {

struct NetDotOptions {
  std::string net;
  std::string svg;
};

int net_dot(const NetDotOptions& options) {
  const std::string dot = net_to_dot(load_net_file(isee::resolve_data_file(options.net)));
  if (!options.svg.empty()) render_svg(dot, options.svg);
  if (std::fwrite(dot.data(), 1, dot.size(), stdout) != dot.size() || std::fflush(stdout) != 0) {
    throw std::runtime_error("cannot write to stdout");
  }
  return isee::kExitOk;
}

}  // namespace

void add_net_dot_command(isee::Program& program) {
  auto options = std::make_shared<NetDotOptions>();
  CLI::App* cmd =
      program.add_command("net-dot",
                          "Print a network as Graphviz DOT (thesis Fig. 2.2 colours: inputs red, hidden blue, outputs "
                          "green; excitatory synapses red, inhibitory blue)",
                          [options] { return net_dot(*options); });
  cmd->add_option("--net", options->net, "Network JSON file")->required();
  cmd->add_option("--svg", options->svg, "Also render to this SVG file with Graphviz dot -Tsvg");
}

}  // namespace hinton::cli
