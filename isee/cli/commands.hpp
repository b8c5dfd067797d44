#pragma once
#include "common/app.hpp"

namespace isee::cli {
void add_run_commands(Program& program);       // isee run, isee resume
void add_stats_command(Program& program);      // isee stats
void add_control_commands(Program& program);   // isee status, isee ctl
void add_speed_command(Program& program);      // isee speed, isee sweep
void add_fft_command(Program& program);        // isee fft
void add_export_command(Program& program);     // isee export
void add_simplify_command(Program& program);   // isee simplify
void add_plot_command(Program& program);       // isee plot
void add_keygen_command(Program& program);     // isee keygen
void add_best_command(Program& program);       // isee best, isee assemble
void add_gait_command(Program& program);       // isee gait
void add_replay_command(Program& program);     // isee replay
void add_report_command(Program& program);     // isee report
void add_dashboard_command(Program& program);  // isee dashboard
void add_replicate_command(Program& program);  // isee replicate
void add_solve_command(Program& program);      // isee solve
void add_robust_command(Program& program);     // isee robust
void add_tune_command(Program& program);       // isee tune
}  // namespace isee::cli
