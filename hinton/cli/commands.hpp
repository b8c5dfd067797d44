#pragma once
// The `hinton` subcommands; each lives in hinton/cli/<command>.cpp and registers itself on the
// program. main.cpp only lists these calls.
#include "common/app.hpp"

namespace hinton::cli {

void add_run_net_command(isee::Program& program);   // run-net: step a network, CSV of outputs
void add_net_dot_command(isee::Program& program);   // net-dot: Graphviz DOT (and SVG) of a network
void add_validate_command(isee::Program& program);  // validate: check a network file

}  // namespace hinton::cli
