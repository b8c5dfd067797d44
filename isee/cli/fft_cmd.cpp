// `isee fft --net FILE --neuron ID [--neuron ID ...] [--seconds 5] [--json]`: spectral analysis of
// neuron outputs while the controller walks (thesis Table 4.4 and Fig. 4.12): dominant frequency,
// amplitude (max - min) / 2, and the phase shift of every neuron relative to the first.
#include <cmath>
#include <cstdio>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/analysis/spectrum.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

struct FftArgs {
  std::string net, robot;
  std::vector<std::uint32_t> neurons;
  double seconds = 5.0, skip_s = 3.0;
  std::uint64_t seed = 1;
  bool json = false;
};

}  // namespace

void add_fft_command(Program& program) {
  auto a = std::make_shared<FftArgs>();
  auto* cmd =
      program.add_command("fft", "Dominant frequency, amplitude and phase shifts of neuron outputs while walking", [a] {
        const auto net = hinton::load_net_file(resolve_data_file(a->net));
        for (auto id : a->neurons) {
          bool found = false;
          for (const auto& n : net.neurons) found = found || n.id == id;
          if (!found) throw InputError("network '" + a->net + "' has no neuron " + std::to_string(id));
        }
        const auto gait = gait_settings_of(net);
        hinton::LocalSimPort port(yars::load_robot(hinton::gait_robot(gait, a->robot)), 1);
        const double period = port.layout().control_period_s;
        const auto skip = static_cast<std::uint64_t>(std::llround(a->skip_s / period));
        hinton::EvalTask task;
        task.network = net;
        task.spec.steps = static_cast<std::uint32_t>(skip + std::llround(a->seconds / period));
        task.spec.trial_seeds = {a->seed};
        apply_gait(gait, task.spec);
        std::vector<std::vector<double>> series(a->neurons.size());
        std::vector<std::size_t> column;
        hinton::EvaluateOptions opt;
        opt.trace = [&](const hinton::TraceTick& t) {
          if (column.empty())
            for (auto id : a->neurons)
              for (std::size_t c = 0; c < t.neuron_ids.size(); ++c)
                if (t.neuron_ids[c] == id) column.push_back(c);
          if (t.observation.step <= skip) return;
          for (std::size_t i = 0; i < column.size(); ++i) series[i].push_back(t.neuron_outputs[column[i]]);
        };
        std::vector<hinton::EvalTask> tasks{task};
        const auto r = hinton::evaluate(tasks, port, opt).at(0);
        if (r.status == hinton::EvalStatus::Error) throw InputError(r.error);
        if (series[0].size() < 8)
          throw InputError("the robot stopped (" + std::string(hinton::eval_status_name(r.status)) + ") after " +
                           std::to_string(r.ticks) + " ticks: too few samples after the " + std::to_string(a->skip_s) +
                           " s skipped");
        const auto shifts = analysis::phase_shifts_deg(series);
        std::string json = "{\"net\": " + json_string(a->net) + ", \"samples\": " + std::to_string(series[0].size()) +
                           ", \"rate_hz\": " + json_number(1.0 / period) +
                           ", \"status\": " + json_string(hinton::eval_status_name(r.status)) + ", \"neurons\": [";
        if (!a->json) std::printf("%-8s %12s %10s %12s\n", "neuron", "freq (Hz)", "amplitude", "phase (deg)");
        for (std::size_t i = 0; i < series.size(); ++i) {
          const auto tone = analysis::dominant_tone(series[i], 1.0 / period);
          json += std::string(i ? ", " : "") + "{\"id\": " + std::to_string(a->neurons[i]) +
                  ", \"frequency_hz\": " + json_number(tone.frequency_hz) +
                  ", \"amplitude\": " + json_number(tone.amplitude) +
                  ", \"phase_shift_deg\": " + json_number(shifts[i]) + "}";
          if (!a->json)
            std::printf("%-8u %12.4f %10.4f %12.1f\n", a->neurons[i], tone.frequency_hz, tone.amplitude, shifts[i]);
        }
        if (a->json) std::printf("%s]}\n", json.c_str());
        return kExitOk;
      });
  cmd->add_option("--net", a->net, "Controller network (JSON)")->required();
  cmd->add_option("--neuron", a->neurons, "Neuron id (repeat for phase shifts relative to the first)")->required();
  cmd->add_option("--seconds", a->seconds, "Seconds analysed")->check(CLI::Range(0.1, 3600.0))->capture_default_str();
  cmd->add_option("--skip-s", a->skip_s, "Seconds walked before the analysis starts")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  cmd->add_option("--robot", a->robot, "Robot (default: the file's metadata, else aibo)");
  cmd->add_option("--seed", a->seed, "Seed (sensor noise)")->capture_default_str();
  cmd->add_flag("--json", a->json, "Print JSON");
}

}  // namespace isee::cli
