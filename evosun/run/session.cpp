#include "evosun/run/session.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include "common/app.hpp"
#include "common/paths.hpp"

namespace evosun {
namespace {

double now_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string progress_line(const RunProgress& p) {
  std::ostringstream line;
  line.precision(4);
  line << "gen " << p.stats.generation << " | " << static_cast<long>(p.evaluations_per_s) << " eval/s | "
       << p.evaluations_total << " evals";
  for (const auto& pop : p.stats.populations)
    line << " | " << pop.name << " n=" << pop.size << " best " << pop.best.fitness.value_or(0) << " mean "
         << pop.mean_fitness;
  return line.str();
}

// The budgets in force: the record's (overrides included) and the experiment's fitness target.
Budget budget_of(const RunRecord& r, const Experiment& e) {
  return Budget{r.generations, r.evaluations, r.time_s, e.budget.fitness};
}

}  // namespace

Session start_session(const NewRunArgs& args) {
  const auto path = isee::resolve_data_file(args.config);
  auto experiment = load_experiment(path);
  RunRecord rec;
  rec.experiment_path = std::filesystem::absolute(path).string();
  rec.experiment_yaml = read_text(path);
  rec.seed = args.seed.value_or(experiment.seed);
  rec.workers = args.workers.value_or(experiment.workers);
  rec.generations = args.generations ? args.generations : experiment.budget.generations;
  rec.evaluations = experiment.budget.evaluations;
  rec.time_s = experiment.budget.time_s;
  rec.run_id = std::filesystem::path(args.run_dir).filename().string() + "-seed" + std::to_string(rec.seed);
  rec.command_line = args.command_line;
  auto store = RunStore::create(args.run_dir, rec);
  auto evolution = std::make_unique<Evolution>(experiment.evolution, rec.seed);
  store.save_initial(evolution->state());
  store.add_config_change(0, "start: " + args.command_line);
  return Session{args.run_dir, std::move(store), std::move(experiment), std::move(evolution), false};
}

namespace {

Experiment recorded_experiment(const RunRecord& rec) {
  return parse_experiment(rec.experiment_yaml, rec.experiment_path + " (as recorded in the run)",
                          std::filesystem::path(rec.experiment_path).parent_path(), false);
}

EvolutionState checkpoint_of(RunStore& store, const std::string& dir) {
  auto state = store.load_checkpoint();
  if (!state) throw isee::InputError("the run in '" + dir + "' has no checkpoint");
  return std::move(*state);
}

}  // namespace

Session resume_session(const std::string& dir, std::optional<std::uint64_t> generations) {
  auto store = RunStore::open(dir);
  auto rec = store.record();
  if (generations) {
    rec.generations = *generations;
    store.update_budget(rec);
  }
  auto experiment = recorded_experiment(rec);
  auto evolution = std::make_unique<Evolution>(checkpoint_of(store, dir));
  const bool finished = budget_reached(budget_of(rec, experiment), evolution->generation(), store.evaluations_done(),
                                       0.0, store.best_task_fitness());
  store.add_config_change(evolution->generation(),
                          generations ? "resume --generations " + std::to_string(*generations) : "resume");
  return Session{dir, std::move(store), std::move(experiment), std::move(evolution), finished};
}

ResumePreview preview_resume(const std::string& dir, std::optional<std::uint64_t> generations) {
  auto store = RunStore::open(dir);
  auto rec = store.record();
  if (generations) rec.generations = *generations;
  ResumePreview p;
  const auto experiment = recorded_experiment(rec);
  p.robot = experiment.robot;
  p.workers = std::max(1u, rec.workers);
  p.generation = checkpoint_of(store, dir).generation;
  p.finished = budget_reached(budget_of(rec, experiment), p.generation, store.evaluations_done(), 0.0,
                              store.best_task_fitness());
  return p;
}

int drive_session(Session& s, RunEvaluator& evaluator, const std::atomic<int>& interrupts, const std::string& who,
                  const SessionHooks& extra) {
  if (s.finished) {
    spdlog::info("the run in '{}' is finished (generation {})", s.dir, s.evolution->generation());
    return 0;
  }
  const auto& rec = s.store.record();
  spdlog::info("run {}: robot {}, {} population(s), {}, generation {}{}", rec.run_id, s.experiment.robot,
               s.evolution->state().populations.size(), who, s.evolution->generation(),
               rec.generations ? ", until generation " + std::to_string(*rec.generations) : ", until stopped");
  s.store.add_event(s.evolution->generation(), "session_start", who);
  RunHooks hooks;
  hooks.clock = now_s;
  hooks.stop_requested = [&] {
    if (extra.at_boundary && interrupts.load() == 0) extra.at_boundary();
    return interrupts.load() > 0;
  };
  hooks.stop_evaluation = [&] {
    if (extra.poll) extra.poll();
    return interrupts.load() > 0;
  };
  hooks.on_generation = [&](const RunProgress& p) {
    const auto note = evaluator.progress_note();
    spdlog::info("{}{}", progress_line(p), note.empty() ? "" : " | " + note);
    if (extra.on_generation) extra.on_generation(p);
  };
  const auto end = run_generations(*s.evolution, evaluator, trial_combining(s.experiment), s.store,
                                   budget_of(rec, s.experiment), hooks);
  s.store.add_event(s.evolution->generation(), end == RunEnd::Budget ? "budget_reached" : "stopped", "");
  if (end == RunEnd::Stopped)
    spdlog::info("stopped at generation {}; continue with: isee resume {}", s.evolution->generation(), s.dir);
  else if (s.experiment.budget.fitness && s.store.best_task_fitness() >= *s.experiment.budget.fitness)
    spdlog::info("solved: an evaluation reached fitness {} by generation {} ({} evaluations)",
                 *s.experiment.budget.fitness, s.evolution->generation(), s.store.evaluations_done());
  else
    spdlog::info("budget reached after generation {}", s.evolution->generation());
  return 0;
}

}  // namespace evosun
