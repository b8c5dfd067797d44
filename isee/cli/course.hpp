#pragma once
// Runs networks over the test course (isee speed, isee sweep): every (network, run) pair is one
// episode, all of them evaluated together so their ticks share simulator batches.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hinton/core/net_spec.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/eval/gait_settings.hpp"
#include "isee/analysis/speed.hpp"

namespace isee::cli {

// What a network file says it was evolved with (robot, sensor noise, contact sensors, substeps,
// updates per tick; hinton/eval/gait_settings.hpp). Throws isee::InputError naming the problem.
hinton::GaitSettings gait_settings_of(const hinton::NetSpec& net);
// Fills what the caller left unset in `spec` from the file's settings.
void apply_gait(const hinton::GaitSettings& gait, hinton::EvalSpec& spec);

using hinton::observable_index;  // hinton/eval/sim_port.hpp

struct CourseOptions {
  std::string robot;  // empty: the network file's robot, else aibo
  // The episode's conditions; what is unset (sensor noise, contact sensors, substeps) comes from
  // the network file's settings, then from the robot.
  hinton::SimSettings sim;
  unsigned runs = 10;
  std::uint64_t seed = 1;
  double flying_start_s = 3.0, max_s = 30.0, distance_m = 1.0;
};

// "flat" or "barriers", as --env names the terrain.
std::string terrain_name(const hinton::SimSettings& sim);

struct CourseRun {
  std::uint64_t seed = 0;
  analysis::CourseResult course;
  std::string status;  // ok, fell
};

struct CourseSummary {
  std::vector<CourseRun> runs;
  double mean_cm_s = 0, min_cm_s = 0, max_cm_s = 0, drift_deg_per_m = 0;
  unsigned reached = 0;
  unsigned fell = 0;  // runs that ended in a fall
};

// The episode of run `run` (seed options.seed + run) of `net` on the course's conditions, `steps`
// ticks long; what the options leave unset comes from the file's settings. Shared by isee speed,
// sweep and gait, so that they always measure under the same conditions.
hinton::EvalTask course_task(const hinton::NetSpec& net, const hinton::GaitSettings& gait, const CourseOptions& options,
                             std::uint64_t task_id, unsigned run, std::uint32_t steps);

// A CLI11 check of a flag that sets one episode setting: the value is judged by the settings'
// one validation (isee::settings_problems), so a flag accepts exactly what the simulator does.
CLI::Validator settings_check(void (*set)(isee::EpisodeSettings&, double));

// The command-line flags of CourseOptions: the episode's conditions (robot, env, noise, contact,
// mass, strength, friction, substeps), and with them the course's (runs, seed, flying start, limit, distance).
void add_episode_options(CLI::App* cmd, CourseOptions& options);
void add_course_options(CLI::App* cmd, CourseOptions& options);

// One summary per network. Throws isee::InputError for a network that cannot run on the robot.
std::vector<CourseSummary> run_course(const std::vector<hinton::NetSpec>& nets, const CourseOptions& options);

// A network on the course under some conditions. Cases share the first case's robot and the
// first network's file settings (variants of one controller), and run together, so their ticks
// share simulator batches.
struct CourseCase {
  const hinton::NetSpec* net = nullptr;
  const CourseOptions* options = nullptr;
};
std::vector<CourseSummary> run_course_cases(const std::vector<CourseCase>& cases);

}  // namespace isee::cli
