// `isee gait --net FILE [--runs 3] [--seconds 8] [--json]`: is it a gait or an exploit of the
// simulator? Per run, after the flying start: trunk height and tilt, paw lift-off per stride
// cycle, stance slip against trunk speed (analysis/gait_check.hpp); then the test-course speed
// with the physics step halved, which must stay within 5 %. Exit status 1 when a check fails.
#include <cmath>
#include <cstdio>
#include <map>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/analysis/gait_check.hpp"
#include "isee/analysis/spectrum.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

constexpr double kMaxStepChange = 0.05;  // speed change allowed when the physics step is halved
const char* const kLegs[] = {"rf", "rh", "lh", "lf"};

struct GaitArgs {
  std::string net;
  CourseOptions course;
  double seconds = 8.0;
  bool json = false;
};

struct Recorded {
  std::vector<analysis::GaitSample> samples;
  std::vector<double> swing;  // rf1.q, for the stride frequency
  std::string status;
};

std::string run_json(std::uint64_t seed, const Recorded& rec, const analysis::GaitReport& r) {
  std::string paws;
  for (std::size_t p = 0; p < r.paws.size(); ++p)
    paws += std::string(p ? ", " : "") + "{\"paw\": " + json_string(kLegs[p]) + ", \"liftoff_fraction\": " +
            json_number(r.paws[p].liftoff_fraction) + ", \"duty\": " + json_number(r.paws[p].duty) + ", \"slip_m_s\": " +
            json_number(r.paws[p].slip_m_s) + "}";
  std::string problems;
  for (std::size_t i = 0; i < r.problems.size(); ++i) problems += std::string(i ? ", " : "") + json_string(r.problems[i]);
  return "{\"seed\": " + std::to_string(seed) + ", \"status\": " + json_string(rec.status) + ", \"stride_hz\": " +
         json_number(r.stride_hz) + ", \"cycles\": " + std::to_string(r.cycles) + ", \"trunk_speed_cm_s\": " +
         json_number(100 * r.trunk_speed_m_s) + ", \"min_height_m\": " + json_number(r.min_height_m) +
         ", \"mean_height_m\": " + json_number(r.mean_height_m) + ", \"max_abs_roll_rad\": " + json_number(r.max_abs_roll_rad) +
         ", \"max_abs_pitch_rad\": " + json_number(r.max_abs_pitch_rad) + ", \"slip_ratio\": " + json_number(r.slip_ratio) +
         ", \"paws\": [" + paws + "], \"problems\": [" + problems + "]}";
}

}  // namespace

void add_gait_command(Program& program) {
  auto a = std::make_shared<GaitArgs>();
  a->course.runs = 3;
  auto* cmd = program.add_command("gait", "Check that a controller walks rather than exploits the simulator", [a] {
    const auto net = hinton::load_net_file(resolve_data_file(a->net));
    const auto gait = gait_settings_of(net);
    const auto model = yars::load_robot(hinton::gait_robot(gait, a->course.robot));
    hinton::LocalSimPort port(model, 2);
    const auto& layout = port.layout();
    const std::size_t ix = observable_index(layout.observables, "x"), iy = observable_index(layout.observables, "y"),
                      iz = observable_index(layout.observables, "z"), iroll = observable_index(layout.observables, "roll"),
                      ipitch = observable_index(layout.observables, "pitch"), iswing = observable_index(layout.observables, "rf1.q");
    std::vector<std::size_t> iforce, ipaw;
    for (const char* leg : kLegs) {
      iforce.push_back(observable_index(layout.observables, std::string(leg) + ".paw_force"));
      ipaw.push_back(observable_index(layout.observables, std::string(leg) + ".paw_x"));
    }
    const double period = layout.control_period_s;
    const auto skip = static_cast<std::uint64_t>(std::llround(a->course.flying_start_s / period));
    const auto steps = static_cast<std::uint32_t>(skip + std::llround(a->seconds / period));
    std::vector<hinton::EvalTask> tasks;
    for (unsigned k = 0; k < a->course.runs; ++k) tasks.push_back(course_task(net, gait, a->course, k, k, steps));
    std::vector<Recorded> rec(tasks.size());
    hinton::EvaluateOptions opt;
    opt.trace = [&](const hinton::TraceTick& tick) {
      if (tick.observation.step <= skip) return;
      const auto& v = tick.observation.observables;
      analysis::GaitSample s{tick.observation.t, v[ix], v[iy], v[iz], v[iroll], v[ipitch], {}};
      for (std::size_t p = 0; p < iforce.size(); ++p)
        s.paws.push_back({v[iforce[p]], v[ipaw[p]], v[ipaw[p] + 1], v[ipaw[p] + 2], v[ipaw[p] + 3], v[ipaw[p] + 4]});
      rec[tick.task_id].samples.push_back(std::move(s));
      rec[tick.task_id].swing.push_back(v[iswing]);
    };
    const auto results = hinton::evaluate(tasks, port, opt);
    bool pass = true;
    std::string runs_json;
    for (std::size_t k = 0; k < tasks.size(); ++k) {
      if (results[k].status == hinton::EvalStatus::Error) throw InputError(results[k].error);
      rec[k].status = std::string(hinton::eval_status_name(results[k].status));
      analysis::GaitReport r;
      try {
        if (rec[k].swing.size() < 8) throw std::invalid_argument("too few samples");
        r = analysis::check_gait(rec[k].samples, analysis::dominant_tone(rec[k].swing, 1.0 / period).frequency_hz);
      } catch (const std::invalid_argument& e) {
        r.problems.push_back(std::string("no steady walking to check (") + e.what() + ")");
      }
      if (results[k].status != hinton::EvalStatus::Ok) r.problems.push_back("the episode ended: " + rec[k].status);
      pass = pass && r.ok();
      runs_json += std::string(k ? ", " : "") + run_json(tasks[k].spec.trial_seeds[0], rec[k], r);
      if (!a->json) {
        std::printf("run %zu seed %llu: %s  stride %.2f Hz over %u cycles, trunk %.1f cm/s, height %.3f-%.3f m, "
                    "|roll| <= %.2f, |pitch| <= %.2f rad\n", k, static_cast<unsigned long long>(tasks[k].spec.trial_seeds[0]),
                    r.ok() ? "ok  " : "FAIL", r.stride_hz, r.cycles, 100 * r.trunk_speed_m_s, r.min_height_m,
                    r.mean_height_m, r.max_abs_roll_rad, r.max_abs_pitch_rad);
        for (std::size_t p = 0; p < r.paws.size(); ++p)
          std::printf("    %s: lifts off in %3.0f%% of cycles, duty %.2f, stance slip %.3f m/s\n", kLegs[p],
                      100 * r.paws[p].liftoff_fraction, r.paws[p].duty, r.paws[p].slip_m_s);
        std::printf("    slip / trunk speed %.2f\n", r.slip_ratio);
        for (const auto& why : r.problems) std::printf("    problem: %s\n", why.c_str());
      }
    }
    // The physics step halved: the same course with twice the substeps.
    CourseOptions normal = a->course, fine = a->course;
    const unsigned substeps = a->course.substeps.value_or(gait.substeps.value_or(static_cast<unsigned>(model->substeps)));
    normal.substeps = substeps;
    fine.substeps = 2 * substeps;
    const double v = run_course({net}, normal).at(0).mean_cm_s, vh = run_course({net}, fine).at(0).mean_cm_s;
    const double change = v != 0 ? vh / v - 1.0 : INFINITY;
    const bool step_ok = std::abs(change) <= kMaxStepChange;
    pass = pass && step_ok;
    if (a->json) {
      std::printf("{\"net\": %s, \"runs\": [%s], \"step\": {\"substeps\": %u, \"speed_cm_s\": %s, \"halved_substeps\": %u, "
                  "\"halved_speed_cm_s\": %s, \"change\": %s, \"ok\": %s}, \"pass\": %s}\n",
                  json_string(a->net).c_str(), runs_json.c_str(), substeps, json_number(v).c_str(), 2 * substeps,
                  json_number(vh).c_str(), json_number(change).c_str(), step_ok ? "true" : "false", pass ? "true" : "false");
    } else {
      std::printf("physics step halved (%u -> %u substeps): %.2f -> %.2f cm/s (%+.1f%%, limit 5%%) %s\n", substeps,
                  2 * substeps, v, vh, 100 * change, step_ok ? "ok" : "FAIL");
      std::printf("%s\n", pass ? "a gait: every check passed" : "NOT a gait: a check failed");
    }
    return pass ? kExitOk : kExitFailure;
  });
  cmd->add_option("--net", a->net, "Controller network (JSON)")->required();
  cmd->add_option("--runs", a->course.runs, "Runs (seeds seed, seed+1, ...)")->check(CLI::Range(1u, 100u))->capture_default_str();
  cmd->add_option("--seed", a->course.seed, "Seed of the first run")->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "Seconds analysed after the flying start")->check(CLI::Range(1.0, 600.0))->capture_default_str();
  cmd->add_option("--flying-start-s", a->course.flying_start_s, "Seconds walked before the analysis")->check(CLI::Range(0.0, 600.0))->capture_default_str();
  cmd->add_option("--robot", a->course.robot, "Robot (default: the file's metadata, else aibo)");
  cmd->add_option("--noise", a->course.noise, "Sensor noise sigma (default: the file's, else the robot's)")->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--mass", a->course.mass, "Randomise body masses by +-this fraction")->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--strength", a->course.strength, "Randomise motor strength by +-this fraction")->check(CLI::Range(0.0, 0.9));
  cmd->add_option("--substeps", a->course.substeps, "Physics steps per tick (default: the file's, else the robot's)")->check(CLI::Range(1u, 500u));
  cmd->add_flag("--json", a->json, "Print JSON");
}

}  // namespace isee::cli
