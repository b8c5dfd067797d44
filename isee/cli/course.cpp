#include "isee/cli/course.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "common/app.hpp"
#include "common/parse_number.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {

hinton::GaitSettings gait_settings_of(const hinton::NetSpec& net) {
  try {
    return hinton::read_gait_settings(net);
  } catch (const std::invalid_argument& e) {
    throw InputError("network '" + net.name + "': " + e.what());
  }
}

void apply_gait(const hinton::GaitSettings& gait, hinton::EvalSpec& spec) {
  if (gait.net_updates_per_tick) spec.net_updates_per_tick = *gait.net_updates_per_tick;
  hinton::apply_gait_settings(gait, spec.sim);
}

hinton::EvalTask course_task(const hinton::NetSpec& net, const hinton::GaitSettings& gait, const CourseOptions& o,
                             std::uint64_t task_id, unsigned run, std::uint32_t steps) {
  hinton::EvalTask t;
  t.task_id = task_id;
  t.network = net;
  t.spec.steps = steps;
  t.spec.trial_seeds = {o.seed + run};
  t.spec.sim = o.sim;
  apply_gait(gait, t.spec);
  return t;
}

std::vector<CourseSummary> run_course(const std::vector<hinton::NetSpec>& nets, const CourseOptions& o) {
  std::vector<CourseCase> cases;
  for (const auto& net : nets) cases.push_back({&net, &o});
  return run_course_cases(cases);
}

std::vector<CourseSummary> run_course_cases(const std::vector<CourseCase>& cases) {
  if (cases.empty()) return {};
  const auto gait = gait_settings_of(*cases[0].net);  // a sweep's variants share their file's settings
  const hinton::LocalLanes lanes(yars::load_robot(hinton::gait_robot(gait, cases[0].options->robot)), 2);
  const auto& layout = lanes.ports()[0]->layout();
  const std::size_t ix = observable_index(layout.observables, "x"), iy = observable_index(layout.observables, "y"),
                    iyaw = observable_index(layout.observables, "yaw");
  std::vector<hinton::EvalTask> tasks;
  std::vector<std::size_t> case_of;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& o = *cases[c].options;
    const auto steps = static_cast<std::uint32_t>(std::ceil((o.flying_start_s + o.max_s) / layout.control_period_s));
    for (unsigned k = 0; k < o.runs; ++k) {
      tasks.push_back(course_task(*cases[c].net, gait, o, tasks.size(), k, steps));
      case_of.push_back(c);
    }
  }
  std::map<std::uint64_t, std::vector<analysis::Pose>> paths;
  hinton::EvaluateOptions opt;
  opt.trace = [&](const hinton::TraceTick& tick) {
    const auto& v = tick.observation.observables;
    paths[tick.task_id].push_back({tick.observation.t, v[ix], v[iy], v[iyaw]});
  };
  const auto results = hinton::evaluate_in_lanes(tasks, lanes.ports(), opt);
  std::vector<CourseSummary> out(cases.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    if (results[i].status == hinton::EvalStatus::Error) throw InputError(results[i].error);
    const auto& o = *cases[case_of[i]].options;
    const analysis::CourseSpec course{o.flying_start_s, o.distance_m};
    auto& s = out[case_of[i]];
    CourseRun run;
    run.seed = tasks[i].spec.trial_seeds[0];
    run.status = std::string(hinton::eval_status_name(results[i].status));
    try {
      run.course = analysis::measure_course(paths[i], course);
    } catch (const std::invalid_argument&) {  // fell before the flying start ended: speed 0
    }
    s.runs.push_back(run);
  }
  for (auto& s : out) {
    s.min_cm_s = 1e300;
    s.max_cm_s = -1e300;
    for (const auto& r : s.runs) {
      s.mean_cm_s += r.course.speed_cm_s / s.runs.size();
      s.drift_deg_per_m += r.course.drift_deg_per_m / s.runs.size();
      s.min_cm_s = std::min(s.min_cm_s, r.course.speed_cm_s);
      s.max_cm_s = std::max(s.max_cm_s, r.course.speed_cm_s);
      s.reached += r.course.reached;
      s.fell += r.status == "fell";
    }
  }
  return out;
}

std::string terrain_name(const hinton::SimSettings& sim) {
  return sim.terrain == hinton::SimSettings::Terrain::Barriers ? "barriers" : "flat";
}

CLI::Validator settings_check(void (*set)(isee::EpisodeSettings&, double)) {
  return CLI::Validator(
      [set](std::string& text) -> std::string {
        const auto value = isee::parse_number(text);
        if (!value) return "'" + text + "' is not a number";
        isee::EpisodeSettings s;
        set(s, *value);
        const auto problems = isee::settings_problems(s);
        return problems.empty() ? std::string() : problems.front().message;
      },
      "NUMBER");
}

void add_episode_options(CLI::App* cmd, CourseOptions& o) {
  cmd->add_option("--robot", o.robot, "Robot (default: the file's metadata, else aibo)");
  cmd->add_option_function<std::string>(
         "--env",
         [&o](const std::string& v) {
           o.sim.terrain =
               v == "barriers" ? hinton::SimSettings::Terrain::Barriers : hinton::SimSettings::Terrain::Flat;
         },
         "Environment (default: flat)")
      ->check(CLI::IsMember({"flat", "barriers"}));
  cmd->add_option("--noise", o.sim.sensor_noise,
                  "Sensor noise sigma (default: the file's metadata, else the robot's, 1%)")
      ->check(settings_check([](isee::EpisodeSettings& s, double v) { s.sensor_noise = v; }));
  cmd->add_option_function<std::string>(
         "--contact", [&o](const std::string& v) { o.sim.contact_sensors = v == "on"; },
         "Foot contact sensors on or off (default: the file's, else the robot's)")
      ->check(CLI::IsMember({"on", "off"}));
  cmd->add_option("--mass", o.sim.rand_body_mass, "Randomise body masses by +-this fraction")
      ->check(settings_check([](isee::EpisodeSettings& s, double v) { s.rand_body_mass = v; }));
  cmd->add_option("--strength", o.sim.rand_motor_strength, "Randomise motor strength by +-this fraction")
      ->check(settings_check([](isee::EpisodeSettings& s, double v) { s.rand_motor_strength = v; }));
  cmd->add_option("--friction", o.sim.rand_ground_friction, "Randomise ground friction by +-this fraction")
      ->check(settings_check([](isee::EpisodeSettings& s, double v) { s.rand_ground_friction = v; }));
  cmd->add_option("--substeps", o.sim.substeps, "Physics steps per tick (default: the file's, else the robot's)")
      ->check(settings_check([](isee::EpisodeSettings& s, double v) {
        s.substeps = v >= 0 && v < 4e9 ? static_cast<std::uint32_t>(v) : 0u;  // 0: refused as out of range
      }));
}

void add_course_options(CLI::App* cmd, CourseOptions& o) {
  add_episode_options(cmd, o);
  cmd->add_option("--runs", o.runs, "Runs (seeds seed, seed+1, ...)")
      ->check(CLI::Range(1u, 1000u))
      ->capture_default_str();
  cmd->add_option("--seed", o.seed, "Seed of the first run")->capture_default_str();
  cmd->add_option("--flying-start-s", o.flying_start_s, "Seconds walked before the clock starts")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--max-s", o.max_s, "Give up a run after this many seconds on the course")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--distance", o.distance_m, "Course length along x (m)")
      ->check(CLI::Range(0.01, 100.0))
      ->capture_default_str();
}

}  // namespace isee::cli
