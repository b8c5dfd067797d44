// isee: the user's front door: run and resume experiments, read their statistics.
// Exit codes: 0 done (budget reached or stopped cleanly), 1 bad input or failure, 2 bad command line.
#include "common/app.hpp"
#include "isee/cli/commands.hpp"

int main(int argc, char** argv) {
  isee::Program program("isee", "Evolutionary robotics farm: run ENS3 experiments on the yars Aibo");
  isee::cli::add_run_commands(program);
  isee::cli::add_stats_command(program);
  isee::cli::add_control_commands(program);
  isee::cli::add_speed_command(program);
  isee::cli::add_fft_command(program);
  isee::cli::add_export_command(program);
  isee::cli::add_simplify_command(program);
  isee::cli::add_plot_command(program);
  isee::cli::add_keygen_command(program);
  isee::cli::add_best_command(program);
  isee::cli::add_gait_command(program);
  isee::cli::add_replay_command(program);
  isee::cli::add_report_command(program);
  isee::cli::add_dashboard_command(program);
  isee::cli::add_replicate_command(program);
  isee::cli::add_solve_command(program);
  isee::cli::add_robust_command(program);
  isee::cli::add_tune_command(program);
  return program.run(argc, argv);
}
