// `isee run CONFIG --run-dir DIR [--seed S] [--generations G] [--workers N]` and `isee resume DIR`.
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>

#include "common/paths.hpp"
#include "evosun/run/run_loop.hpp"
#include "hinton/sim/local_sim_port.hpp"
#include "isee/cli/commands.hpp"
#include "yars/load/robot_loader.hpp"

namespace isee::cli {
namespace {

std::atomic<int> g_interrupts{0};
extern "C" void on_interrupt(int) { g_interrupts.fetch_add(1); }

struct RunArgs {
  std::string config;
  std::string run_dir;
  std::optional<std::uint64_t> seed;
  std::optional<std::uint64_t> generations;
  std::optional<unsigned> workers;
  std::string command_line;
};

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string progress_line(const evosun::RunProgress& p) {
  std::ostringstream line;
  line.precision(4);
  line << "gen " << p.stats.generation << " | " << static_cast<long>(p.evaluations_per_s) << " eval/s | "
       << p.evaluations_total << " evals";
  for (const auto& pop : p.stats.populations)
    line << " | " << pop.name << " n=" << pop.size << " best " << pop.best.fitness.value_or(0) << " mean "
         << pop.mean_fitness;
  return line.str();
}

// Runs (or continues) the run in `store` until its budget or Ctrl-C.
int drive(evosun::RunStore& store, const std::string& dir, const evosun::Experiment& experiment,
          evosun::Evolution& evolution) {
  const auto& rec = store.record();
  const unsigned threads = std::max(1u, rec.workers);
  auto model = yars::load_robot(experiment.robot);
  hinton::LocalSimPort port(model, threads);
  if (port.layout().robot != experiment.robot && experiment.robot.find('/') == std::string::npos)
    spdlog::warn("experiment robot '{}' loaded as '{}'", experiment.robot, port.layout().robot);
  evosun::InlineEvaluator evaluator(port, experiment.evaluation, experiment.sum_trials, experiment.evolution.trials);
  evaluator.set_cancel([] { return g_interrupts.load() > 0; });
  evosun::Budget budget{rec.generations, rec.evaluations, rec.time_s};

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  spdlog::info("run {}: robot {}, {} population(s), {} evaluation thread(s), generation {}{}", rec.run_id,
               experiment.robot, evolution.state().populations.size(), threads, evolution.generation(),
               rec.generations ? ", until generation " + std::to_string(*rec.generations) : ", until stopped");
  store.add_event(evolution.generation(), "session_start", "threads=" + std::to_string(threads));
  evosun::RunHooks hooks;
  hooks.clock = now_s;
  hooks.stop_requested = [] { return g_interrupts.load() > 0; };
  hooks.on_generation = [](const evosun::RunProgress& p) { spdlog::info("{}", progress_line(p)); };
  const auto end = evosun::run_generations(evolution, evaluator, store, budget, hooks);
  store.add_event(evolution.generation(), end == evosun::RunEnd::Budget ? "budget_reached" : "stopped", "");
  if (end == evosun::RunEnd::Stopped)
    spdlog::info("stopped at generation {}; continue with: isee resume {}", evolution.generation(), dir);
  else
    spdlog::info("budget reached after generation {}", evolution.generation());
  return kExitOk;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

void add_run_commands(Program& program) {
  auto run = std::make_shared<RunArgs>();
  auto* cmd = program.add_command("run", "Start a new evolution run of an experiment", [run] {
    const auto path = resolve_data_file(run->config);
    auto experiment = evosun::load_experiment(path);
    evosun::RunRecord rec;
    rec.experiment_path = path.string();
    rec.experiment_yaml = read_text(path);
    rec.seed = run->seed.value_or(experiment.seed);
    rec.workers = run->workers.value_or(experiment.workers);
    rec.generations = run->generations ? run->generations : experiment.budget.generations;
    rec.evaluations = experiment.budget.evaluations;
    rec.time_s = experiment.budget.time_s;
    rec.run_id = std::filesystem::path(run->run_dir).filename().string() + "-seed" + std::to_string(rec.seed);
    rec.command_line = run->command_line;
    auto store = evosun::RunStore::create(run->run_dir, rec);
    evosun::Evolution evolution(experiment.evolution, rec.seed);
    store.save_initial(evolution.state());
    store.add_config_change(0, "start: " + rec.experiment_path);
    return drive(store, run->run_dir, experiment, evolution);
  });
  cmd->add_option("config", run->config, "Experiment file (YAML), e.g. experiments/demo.yaml")->required();
  cmd->add_option("--run-dir", run->run_dir, "Directory for the run (holds run.db)")->required();
  cmd->add_option("--seed", run->seed, "Run seed (default: the experiment's)");
  cmd->add_option("--generations", run->generations, "Stop after this many generations (default: the experiment's budget)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--workers", run->workers, "Evaluation workers (default: the experiment's)")->check(CLI::Range(1u, 1024u));
  cmd->parse_complete_callback([run, cmd] {
    std::ostringstream line;
    line << "isee run " << run->config << " --run-dir " << run->run_dir;
    if (run->seed) line << " --seed " << *run->seed;
    if (run->generations) line << " --generations " << *run->generations;
    if (run->workers) line << " --workers " << *run->workers;
    run->command_line = line.str();
    (void)cmd;
  });

  auto dir = std::make_shared<std::string>();
  auto extra_generations = std::make_shared<std::optional<std::uint64_t>>();
  auto* res = program.add_command("resume", "Continue a stopped or killed run with its recorded settings", [dir, extra_generations] {
    auto store = evosun::RunStore::open(*dir);
    auto rec = store.record();
    if (*extra_generations) {
      rec.generations = **extra_generations;
      store.update_budget(rec);
      store.add_config_change(0, "resume --generations " + std::to_string(**extra_generations));
    }
    auto experiment = evosun::parse_experiment(rec.experiment_yaml, rec.experiment_path + " (recorded)",
                                               std::filesystem::path(rec.experiment_path).parent_path(), false);
    auto state = store.load_checkpoint();
    if (!state) throw InputError("run in '" + *dir + "' has no checkpoint");
    evosun::Evolution evolution(std::move(*state));
    const evosun::Budget budget{rec.generations, rec.evaluations, rec.time_s};
    if (budget_reached(budget, evolution.generation(), store.evaluations_done(), 0.0)) {
      spdlog::info("run in '{}' is finished (generation {})", *dir, evolution.generation());
      return kExitOk;
    }
    return drive(store, *dir, experiment, evolution);
  });
  res->add_option("dir", *dir, "Run directory")->required();
  res->add_option("--generations", *extra_generations, "New generation budget (recorded in the run)")
      ->check(CLI::PositiveNumber);
}

}  // namespace isee::cli
