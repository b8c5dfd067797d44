// yars: the isee robot simulator (ODE). Subcommands: describe, episode, serve (yars/wire).
// Exit codes: 0 ok, 1 bad input or runtime error, 2 bad command line (common/app.hpp).
#include "common/app.hpp"
#include "yars/cli/describe_command.hpp"
#include "yars/cli/episode_command.hpp"
#include "yars/wire/serve_cmd.hpp"

int main(int argc, char** argv) {
  isee::Program program("yars", "yars: ODE simulator of the Sony Aibo ERS-7 (and any URDF robot) for isee");
  yars::add_describe_command(program);
  yars::add_episode_command(program);
  yars::wire::add_serve_command(program);
  return program.run(argc, argv);
}
