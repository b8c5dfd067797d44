// `isee plot fitness --run-dir DIR --out FILE.svg`: best and mean fitness per generation and
// population; `isee plot neurons --net FILE --neuron ID [...] [--seconds 5] --out FILE.svg`: neuron
// outputs over time while the controller walks (thesis Figs. 3.5, 4.5).
#include <spdlog/spdlog.h>

#include <cmath>
#include <fstream>
#include <map>

#include "common/paths.hpp"
#include "evosun/store/run_store.hpp"
#include "hinton/eval/evaluate.hpp"
#include "hinton/io/net_json.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/analysis/svg_plot.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/course.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

struct PlotArgs {
  std::string what, run_dir, net, out, robot;
  std::vector<std::uint32_t> neurons;
  double seconds = 5.0;
  std::uint64_t seed = 1;
};

analysis::Chart fitness_chart(const std::string& dir) {
  auto store = evosun::RunStore::open(dir);
  std::map<std::string, std::pair<analysis::Series, analysis::Series>> by_pop;
  for (const auto& g : store.generations())
    for (const auto& p : g.populations) {
      auto& [best, mean] = by_pop[p.name];
      best.name = p.name + " best";
      mean.name = p.name + " mean";
      best.x.push_back(static_cast<double>(g.index));
      best.y.push_back(p.best);
      mean.x.push_back(static_cast<double>(g.index));
      mean.y.push_back(p.mean);
    }
  if (by_pop.empty()) throw InputError("the run in '" + dir + "' has no generation yet");
  analysis::Chart c{"fitness of " + store.record().run_id, "generation", "fitness", {}, false};
  for (auto& [name, s] : by_pop) {
    c.series.push_back(s.first);
    c.series.push_back(s.second);
  }
  return c;
}

analysis::Chart neuron_chart(const PlotArgs& a) {
  const auto net = hinton::load_net_file(resolve_data_file(a.net));
  const auto gait = gait_settings_of(net);
  hinton::LocalSimPort port(yars::load_robot(hinton::gait_robot(gait, a.robot)), 1);
  hinton::EvalTask task;
  task.network = net;
  task.spec.steps = static_cast<std::uint32_t>(std::ceil(a.seconds / port.layout().control_period_s));
  task.spec.trial_seeds = {a.seed};
  apply_gait(gait, task.spec);
  analysis::Chart c{"neuron outputs of " + (net.name.empty() ? a.net : net.name), "t (s)", "output", {}, false};
  for (auto id : a.neurons) {
    bool found = false;
    for (const auto& n : net.neurons) found = found || n.id == id;
    if (!found) throw InputError("network '" + a.net + "' has no neuron " + std::to_string(id));
    c.series.push_back({"neuron " + std::to_string(id), {}, {}});
  }
  hinton::EvaluateOptions opt;
  opt.trace = [&](const hinton::TraceTick& t) {
    for (std::size_t k = 0; k < a.neurons.size(); ++k)
      for (std::size_t i = 0; i < t.neuron_ids.size(); ++i)
        if (t.neuron_ids[i] == a.neurons[k]) {
          c.series[k].x.push_back(t.observation.t);
          c.series[k].y.push_back(t.neuron_outputs[i]);
        }
  };
  std::vector<hinton::EvalTask> tasks{task};
  const auto r = hinton::evaluate(tasks, port, opt).at(0);
  if (r.status == hinton::EvalStatus::Error) throw InputError(r.error);
  return c;
}

}  // namespace

void write_svg(const analysis::Chart& chart, const std::string& out) {
  std::ofstream f(out);
  if (!(f << analysis::render_svg(chart))) throw InputError("cannot write '" + out + "'");
  spdlog::info("wrote {}", out);
}

void add_plot_command(Program& program) {
  auto a = std::make_shared<PlotArgs>();
  auto* cmd = program.add_command(
      "plot", "Plot fitness per generation (fitness) or neuron outputs over time (neurons) as SVG", [a] {
        if (a->what == "fitness") {
          if (a->run_dir.empty()) throw InputError("plot fitness needs --run-dir");
          write_svg(fitness_chart(a->run_dir), a->out);
        } else {
          if (a->net.empty() || a->neurons.empty())
            throw InputError("plot neurons needs --net and at least one --neuron");
          write_svg(neuron_chart(*a), a->out);
        }
        return kExitOk;
      });
  cmd->add_option("what", a->what, "fitness or neurons")->required()->check(CLI::IsMember({"fitness", "neurons"}));
  cmd->add_option("--out", a->out, "SVG file to write")->required();
  cmd->add_option("--run-dir", a->run_dir, "Run directory (fitness)");
  cmd->add_option("--net", a->net, "Controller network (neurons)");
  cmd->add_option("--neuron", a->neurons, "Neuron id, repeatable (neurons)");
  cmd->add_option("--seconds", a->seconds, "Seconds walked (neurons)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  cmd->add_option("--robot", a->robot, "Robot (neurons; default: the file's metadata, else aibo)");
  cmd->add_option("--seed", a->seed, "Seed (neurons)")->capture_default_str();
}

}  // namespace isee::cli
