// `isee gait --net FILE [--runs 3] [--seconds 8] [--json]`: is it a gait or an exploit of the
// simulator? Per run, after the flying start: trunk height and tilt, paw lift-off per stride
// cycle, stance slip against trunk speed (analysis/gait_check.hpp); then the test-course speed
// with the physics step halved, which must stay within 5 %. Exit status 1 when a check fails.
#include <cstdio>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "hinton/io/net_json.hpp"
#include "isee/analysis/net_size.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/gait_run.hpp"

namespace isee::cli {
namespace {

struct GaitArgs {
  std::string net;
  CourseOptions course;
  double seconds = 8.0;
  bool json = false;
};

std::string run_json(std::uint64_t seed, const std::string& status, const analysis::GaitReport& r) {
  std::string paws;
  for (std::size_t p = 0; p < r.paws.size(); ++p)
    paws += std::string(p ? ", " : "") + "{\"paw\": " + json_string(kLegs[p]) +
            ", \"liftoff_fraction\": " + json_number(r.paws[p].liftoff_fraction) +
            ", \"duty\": " + json_number(r.paws[p].duty) + ", \"slip_m_s\": " + json_number(r.paws[p].slip_m_s) + "}";
  std::string problems;
  for (std::size_t i = 0; i < r.problems.size(); ++i)
    problems += std::string(i ? ", " : "") + json_string(r.problems[i]);
  return "{\"seed\": " + std::to_string(seed) + ", \"status\": " + json_string(status) +
         ", \"stride_hz\": " + json_number(r.stride_hz) + ", \"cycles\": " + std::to_string(r.cycles) +
         ", \"trunk_speed_cm_s\": " + json_number(100 * r.trunk_speed_m_s) +
         ", \"min_height_m\": " + json_number(r.min_height_m) + ", \"mean_height_m\": " + json_number(r.mean_height_m) +
         ", \"max_abs_roll_rad\": " + json_number(r.max_abs_roll_rad) +
         ", \"max_abs_pitch_rad\": " + json_number(r.max_abs_pitch_rad) +
         ", \"slip_ratio\": " + json_number(r.slip_ratio) + ", \"paws\": [" + paws + "], \"problems\": [" + problems +
         "]}";
}

std::string size_json(const analysis::NetSize& s) {
  return "{\"thesis_neurons\": " + std::to_string(s.thesis_neurons()) +
         ", \"used_inputs\": " + std::to_string(s.used_inputs) + ", \"hidden\": " + std::to_string(s.hidden) +
         ", \"outputs\": " + std::to_string(s.outputs) +
         ", \"hidden_and_outputs\": " + std::to_string(s.hidden_and_outputs()) +
         ", \"synapses\": " + std::to_string(s.synapses) + "}";
}

}  // namespace

void add_gait_command(Program& program) {
  auto a = std::make_shared<GaitArgs>();
  a->course.runs = 3;
  auto* cmd = program.add_command("gait", "Check that a controller walks rather than exploits the simulator", [a] {
    const auto net = hinton::load_net_file(resolve_data_file(a->net));
    const auto v = check_controller_gait(net, a->course, a->seconds);
    std::string runs_json;
    for (std::size_t k = 0; k < v.runs.size(); ++k) {
      const auto& run = v.runs[k];
      const auto& r = run.report;
      runs_json += std::string(k ? ", " : "") + run_json(run.seed, run.status, r);
      if (!a->json) {
        std::printf(
            "run %zu seed %llu: %s  stride %.2f Hz over %u cycles, trunk %.1f cm/s, height %.3f-%.3f m, "
            "|roll| <= %.2f, |pitch| <= %.2f rad\n",
            k, static_cast<unsigned long long>(run.seed), r.ok() ? "ok  " : "FAIL", r.stride_hz, r.cycles,
            100 * r.trunk_speed_m_s, r.min_height_m, r.mean_height_m, r.max_abs_roll_rad, r.max_abs_pitch_rad);
        for (std::size_t p = 0; p < r.paws.size(); ++p)
          std::printf("    %s: lifts off in %3.0f%% of cycles, duty %.2f, stance slip %.3f m/s\n", kLegs[p],
                      100 * r.paws[p].liftoff_fraction, r.paws[p].duty, r.paws[p].slip_m_s);
        std::printf("    slip / trunk speed %.2f\n", r.slip_ratio);
        for (const auto& why : r.problems) std::printf("    problem: %s\n", why.c_str());
      }
    }
    if (a->json) {
      std::printf(
          "{\"net\": %s, \"runs\": [%s], \"step\": {\"substeps\": %u, \"speed_cm_s\": %s, \"halved_substeps\": %u, "
          "\"halved_speed_cm_s\": %s, \"change\": %s, \"ok\": %s}, \"size\": %s, \"pass\": %s}\n",
          json_string(a->net).c_str(), runs_json.c_str(), v.substeps, json_number(v.speed_cm_s).c_str(), 2 * v.substeps,
          json_number(v.halved_speed_cm_s).c_str(), json_number(v.change).c_str(), v.step_ok ? "true" : "false",
          size_json(analysis::net_size(net)).c_str(), v.pass ? "true" : "false");
    } else {
      std::printf("physics step halved (%u -> %u substeps): %.2f -> %.2f cm/s (%+.1f%%, limit 5%%) %s\n", v.substeps,
                  2 * v.substeps, v.speed_cm_s, v.halved_speed_cm_s, 100 * v.change, v.step_ok ? "ok" : "FAIL");
      std::printf("size: %s\n", analysis::describe_size(analysis::net_size(net)).c_str());
      std::printf("%s\n", v.pass ? "a gait: every check passed" : "NOT a gait: a check failed");
    }
    return v.pass ? kExitOk : kExitFailure;
  });
  cmd->add_option("--net", a->net, "Controller network (JSON)")->required();
  cmd->add_option("--runs", a->course.runs, "Runs (seeds seed, seed+1, ...)")
      ->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  cmd->add_option("--seed", a->course.seed, "Seed of the first run")->capture_default_str();
  cmd->add_option("--seconds", a->seconds, "Seconds analysed after the flying start")
      ->check(CLI::Range(1.0, 600.0))
      ->capture_default_str();
  cmd->add_option("--flying-start-s", a->course.flying_start_s, "Seconds walked before the analysis")
      ->check(CLI::Range(0.0, 600.0))
      ->capture_default_str();
  add_episode_options(cmd, a->course);
  cmd->add_flag("--json", a->json, "Print JSON");
}

}  // namespace isee::cli
