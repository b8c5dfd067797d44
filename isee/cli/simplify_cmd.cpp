// `isee simplify --net IN --out OUT [--seconds 10] [--runs 3] [--json]`: the reductions of thesis
// 4.1.1 (analysis/simplify.hpp) using the activity of one walking episode, then the verification of
// 4.1.2: deviation of the motor outputs of original and simplified network over the same episode,
// and the speed of both on the test course.
#include <cmath>
#include <cstdio>
#include <map>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/analysis/net_size.hpp"
#include "isee/analysis/simplify.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

struct Recording {
  std::map<std::uint32_t, analysis::Activity> activity;
  std::vector<std::vector<double>> motors;  // per tick
};

Recording record(const hinton::NetSpec& net, const std::string& robot, double seconds, std::uint64_t seed) {
  const auto gait = gait_settings_of(net);
  hinton::LocalSimPort port(yars::load_robot(hinton::gait_robot(gait, robot)), 1);
  hinton::EvalTask task;
  task.network = net;
  task.spec.steps = static_cast<std::uint32_t>(std::ceil(seconds / port.layout().control_period_s));
  task.spec.trial_seeds = {seed};
  apply_gait(gait, task.spec);
  Recording rec;
  hinton::EvaluateOptions opt;
  opt.trace = [&](const hinton::TraceTick& t) {
    for (std::size_t i = 0; i < t.neuron_ids.size(); ++i) {
      const double o = t.neuron_outputs[i];
      auto& a = rec.activity[t.neuron_ids[i]];
      a.max_abs_output = std::max(a.max_abs_output, std::abs(o));
      a.max_abs_activation =
          std::max(a.max_abs_activation, std::abs(std::atanh(std::clamp(o, -0.999999999, 0.999999999))));
    }
    if (t.observation.step > 0) rec.motors.emplace_back(t.motors.begin(), t.motors.end());
  };
  std::vector<hinton::EvalTask> tasks{task};
  const auto r = hinton::evaluate(tasks, port, opt).at(0);
  if (r.status == hinton::EvalStatus::Error) throw InputError(r.error);
  return rec;
}

std::size_t count_hidden(const hinton::NetSpec& n) {
  return static_cast<std::size_t>(std::count_if(
      n.neurons.begin(), n.neurons.end(), [](const hinton::Neuron& x) { return x.role == hinton::Role::Hidden; }));
}

}  // namespace

void add_simplify_command(Program& program) {
  auto in = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto seconds = std::make_shared<double>(10.0);
  auto json = std::make_shared<bool>(false);
  auto options = std::make_shared<analysis::SimplifyOptions>();
  auto course = std::make_shared<CourseOptions>();
  course->runs = 3;
  auto* cmd = program.add_command("simplify", "Reduce a controller (thesis 4.1.1) and verify the result (4.1.2)", [=] {
    const auto original = hinton::load_net_file(resolve_data_file(*in));
    const auto before = record(original, course->robot, *seconds, course->seed);
    analysis::SimplifyCounts counts;
    auto simplified = analysis::simplify(original, before.activity, *options, counts);
    simplified.name = original.name + "-simplified";
    simplified.metadata["simplified_from"] = *in;
    const auto after = record(simplified, course->robot, *seconds, course->seed);
    double max_dev = 0, sum_dev = 0;
    std::size_t n_dev = 0;
    for (std::size_t k = 0; k < std::min(before.motors.size(), after.motors.size()); ++k)
      for (std::size_t i = 0; i < before.motors[k].size(); ++i) {
        const double d = std::abs(before.motors[k][i] - after.motors[k][i]);
        max_dev = std::max(max_dev, d);
        sum_dev += d;
        ++n_dev;
      }
    const auto speeds = run_course({original, simplified}, *course);
    hinton::save_net_file(simplified, *out);
    const double mean_dev = n_dev ? sum_dev / static_cast<double>(n_dev) : 0.0;
    const auto before_size = analysis::net_size(original), after_size = analysis::net_size(simplified);
    if (*json) {
      std::printf(
          "{\"before\": {\"hidden\": %zu, \"synapses\": %zu, \"thesis_neurons\": %zu, \"hidden_and_outputs\": %zu}, "
          "\"after\": {\"hidden\": %zu, \"synapses\": %zu, \"thesis_neurons\": %zu, \"hidden_and_outputs\": %zu}, "
          "\"removed\": {\"dead_ends\": %zu, \"silent\": %zu, \"short_cuts\": %zu}, \"max_output_deviation\": %s, "
          "\"mean_output_deviation\": %s, \"speed_before_cm_s\": %s, \"speed_after_cm_s\": %s}\n",
          count_hidden(original), original.synapses.size(), before_size.thesis_neurons(),
          before_size.hidden_and_outputs(), count_hidden(simplified), simplified.synapses.size(),
          after_size.thesis_neurons(), after_size.hidden_and_outputs(), counts.dead_ends, counts.silent,
          counts.short_cuts, json_number(max_dev).c_str(), json_number(mean_dev).c_str(),
          json_number(speeds[0].mean_cm_s).c_str(), json_number(speeds[1].mean_cm_s).c_str());
    } else {
      std::printf("hidden neurons %zu -> %zu, synapses %zu -> %zu (dead ends %zu, silent %zu, short cuts %zu)\n",
                  count_hidden(original), count_hidden(simplified), original.synapses.size(),
                  simplified.synapses.size(), counts.dead_ends, counts.silent, counts.short_cuts);
      std::printf("size before: %s\nsize after:  %s\n", analysis::describe_size(before_size).c_str(),
                  analysis::describe_size(after_size).c_str());
      std::printf("motor output deviation: max %.3g, mean %.3g; speed %.2f -> %.2f cm/s\n", max_dev, mean_dev,
                  speeds[0].mean_cm_s, speeds[1].mean_cm_s);
    }
    return kExitOk;
  });
  cmd->add_option("--net", *in, "Controller network (JSON)")->required();
  cmd->add_option("--out", *out, "Where to write the simplified network")->required();
  cmd->add_option("--seconds", *seconds, "Length of the episode that measures activity")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--threshold", options->silent_threshold, "Silent below this |output|")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--linear-limit", options->linear_limit, "Short cuts only below this |activation|")
      ->check(CLI::Range(0.0, 5.0))
      ->capture_default_str();
  cmd->add_option("--runs", course->runs, "Test-course runs for the speed comparison")
      ->check(CLI::Range(1u, 100u))
      ->capture_default_str();
  cmd->add_option("--seed", course->seed, "Seed")->capture_default_str();
  cmd->add_option("--robot", course->robot, "Robot (default: the file's metadata, else aibo)");
  cmd->add_flag("--json", *json, "Print JSON");
}

}  // namespace isee::cli
