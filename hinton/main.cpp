// hinton: runs recurrent neural networks (thesis eq. 2.1/2.2), evaluates them in closed loop with a
// simulator, and serves an evolution server as a worker.
// Exit codes: 0 ok, 1 bad input file or runtime error, 2 bad command line (common/app.hpp).
#include "common/app.hpp"
#include "hinton/cli/commands.hpp"
#include "hinton/sim/eval_cmd.hpp"
#include "hinton/wire/worker_cmd.hpp"

int main(int argc, char** argv) {
  isee::Program program("hinton", "hinton: recurrent neurocontrollers of the isee farm");
  hinton::cli::add_run_net_command(program);
  hinton::cli::add_net_dot_command(program);
  hinton::cli::add_validate_command(program);
  hinton::add_eval_command(program);
  hinton::wire::add_worker_command(program);
  return program.run(argc, argv);
}
