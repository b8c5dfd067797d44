// `isee speed --net FILE [--runs 10] [--seed S] [--env flat|barriers] [--json]`: the thesis's test
// course in simulation, run `runs` times with seeds S, S+1, ... (sensor noise and any requested
// randomisation differ per run): flying start, then the time for 1 m along x.
#include <cmath>
#include <cstdio>
#include <map>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/analysis/speed.hpp"
#include "isee/cli/commands.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

struct SpeedArgs {
  std::string net, robot = "aibo", env = "flat";
  unsigned runs = 10;
  std::uint64_t seed = 1;
  double flying_start_s = 3.0, max_s = 30.0, distance_m = 1.0;
  std::optional<double> noise;
  double mass = 0, strength = 0;
  std::optional<unsigned> substeps;
  bool json = false;
};

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  throw InputError("the simulator has no observable '" + name + "'");
}

}  // namespace

void add_speed_command(Program& program) {
  auto a = std::make_shared<SpeedArgs>();
  auto* cmd = program.add_command("speed", "Measure walking speed on the thesis test course (flying start, 1 m)", [a] {
    const auto net = hinton::load_net_file(resolve_data_file(a->net));
    hinton::LocalSimPort port(yars::load_robot(a->robot), 2);
    const auto& layout = port.layout();
    const std::size_t ix = index_of(layout.observables, "x"), iy = index_of(layout.observables, "y"),
                      iyaw = index_of(layout.observables, "yaw");
    const double period = layout.control_period_s;
    std::vector<hinton::EvalTask> tasks;
    for (unsigned k = 0; k < a->runs; ++k) {
      hinton::EvalTask t;
      t.task_id = k;
      t.network = net;
      t.spec.steps = static_cast<std::uint32_t>(std::ceil((a->flying_start_s + a->max_s) / period));
      t.spec.trial_seeds = {a->seed + k};
      t.spec.sim.terrain = a->env == "barriers" ? hinton::SimSettings::Terrain::Barriers : hinton::SimSettings::Terrain::Flat;
      t.spec.sim.sensor_noise = a->noise;
      t.spec.sim.rand_body_mass = a->mass;
      t.spec.sim.rand_motor_strength = a->strength;
      if (a->substeps) t.spec.sim.substeps = *a->substeps;
      tasks.push_back(std::move(t));
    }
    std::map<std::uint64_t, std::vector<analysis::Pose>> paths;
    hinton::EvaluateOptions opt;
    opt.trace = [&](const hinton::TraceTick& tick) {
      const auto& o = tick.observation.observables;
      paths[tick.task_id].push_back({tick.observation.t, o[ix], o[iy], o[iyaw]});
    };
    const auto results = hinton::evaluate(tasks, port, opt);
    analysis::CourseSpec course{a->flying_start_s, a->distance_m};
    std::string runs_json;
    double sum = 0, lo = 1e300, hi = -1e300, drift = 0;
    unsigned reached = 0;
    for (unsigned k = 0; k < a->runs; ++k) {
      if (results[k].status == hinton::EvalStatus::Error) throw InputError(results[k].error);
      analysis::CourseResult c;
      try {
        c = analysis::measure_course(paths[k], course);
      } catch (const std::invalid_argument&) {  // fell before the flying start ended
        c = analysis::CourseResult{};
      }
      sum += c.speed_cm_s;
      lo = std::min(lo, c.speed_cm_s);
      hi = std::max(hi, c.speed_cm_s);
      drift += c.drift_deg_per_m;
      reached += c.reached;
      runs_json += std::string(k ? ", " : "") + "{\"seed\": " + std::to_string(a->seed + k) + ", \"speed_cm_s\": " +
                   json_number(c.speed_cm_s) + ", \"time_s\": " + json_number(c.time_s) + ", \"reached\": " +
                   (c.reached ? "true" : "false") + ", \"drift_deg_per_m\": " + json_number(c.drift_deg_per_m) +
                   ", \"lateral_m\": " + json_number(c.lateral_m) + ", \"status\": " +
                   json_string(hinton::eval_status_name(results[k].status)) + "}";
      if (!a->json)
        std::printf("run %2u seed %llu: %7.2f cm/s  %s %6.3f s  drift %.2f deg/m  lateral %+.3f m  %s\n", k,
                    static_cast<unsigned long long>(a->seed + k), c.speed_cm_s, c.reached ? "course in" : "walked   ",
                    c.time_s, c.drift_deg_per_m, c.lateral_m,
                    std::string(hinton::eval_status_name(results[k].status)).c_str());
    }
    const double n = a->runs;
    if (a->json) {
      std::printf("{\"net\": %s, \"robot\": %s, \"distance_m\": %s, \"flying_start_s\": %s, \"runs\": [%s], "
                  "\"mean_cm_s\": %s, \"min_cm_s\": %s, \"max_cm_s\": %s, \"drift_deg_per_m\": %s, \"reached\": %u}\n",
                  json_string(a->net).c_str(), json_string(layout.robot).c_str(), json_number(a->distance_m).c_str(),
                  json_number(a->flying_start_s).c_str(), runs_json.c_str(), json_number(sum / n).c_str(),
                  json_number(lo).c_str(), json_number(hi).c_str(), json_number(drift / n).c_str(), reached);
    } else {
      std::printf("mean %.2f cm/s (min %.2f, max %.2f), drift %.2f deg/m, %u of %u runs covered %.2f m\n", sum / n, lo,
                  hi, drift / n, reached, a->runs, a->distance_m);
    }
    return kExitOk;
  });
  cmd->add_option("--net", a->net, "Controller network (JSON)")->required();
  cmd->add_option("--robot", a->robot, "Robot")->capture_default_str();
  cmd->add_option("--runs", a->runs, "Runs (seeds seed, seed+1, ...)")->check(CLI::Range(1u, 1000u))->capture_default_str();
  cmd->add_option("--seed", a->seed, "Seed of the first run")->capture_default_str();
  cmd->add_option("--env", a->env, "Environment")->check(CLI::IsMember({"flat", "barriers"}))->capture_default_str();
  cmd->add_option("--flying-start-s", a->flying_start_s, "Seconds walked before the clock starts")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--max-s", a->max_s, "Give up a run after this many seconds on the course")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--distance", a->distance_m, "Course length along x (m)")->check(CLI::Range(0.01, 100.0))->capture_default_str();
  cmd->add_option("--noise", a->noise, "Sensor noise sigma (default: the robot's, 1%)")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--mass", a->mass, "Randomise body masses by +-this fraction")->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--strength", a->strength, "Randomise motor strength by +-this fraction")->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--substeps", a->substeps, "Physics steps per tick (default: the robot's)")->check(CLI::Range(1u, 1000u));
  cmd->add_flag("--json", a->json, "Print JSON");
}

}  // namespace isee::cli
