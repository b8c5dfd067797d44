#include "evosun/run/run_loop.hpp"

#include <algorithm>
#include <sstream>

#include "common/json_text.hpp"

namespace evosun {

bool budget_reached(const Budget& b, std::uint64_t generations, std::uint64_t evaluations, double time_s,
                    double best_fitness) {
  return (b.generations && generations >= *b.generations) || (b.evaluations && evaluations >= *b.evaluations) ||
         (b.time_s && time_s >= *b.time_s) || (b.fitness && best_fitness >= *b.fitness);
}

TrialCombining trial_combining(const Experiment& experiment) {
  return TrialCombining{experiment.evaluation.combine, experiment.evolution.trials};
}

std::vector<TaskRecord> evaluation_records(std::span<const EvalTask> tasks, std::span<const TaskOutcome> outcomes,
                                           const std::vector<Population>& populations) {
  std::vector<TaskRecord> out;
  out.reserve(tasks.size());
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    const EvalTask& task = tasks[t];
    const hinton::EvalResult& r = outcomes[t].result;
    TaskRecord rec;
    rec.task_id = task.id;
    std::ostringstream members;
    for (std::size_t i = 0; i < task.members.size(); ++i) {
      const auto& m = task.members[i];
      if (i > 0) members << ",";
      members << populations.at(m.population).name << ":" << m.id << (m.credited ? "" : "(partner)");
    }
    rec.members = members.str();
    rec.trial = task.trial;
    rec.seed = task.seed;
    rec.fitness = r.fitness;
    rec.status = std::string(hinton::eval_status_name(r.status));
    std::string terms(1, '{');
    for (std::size_t i = 0; i < r.terms.size(); ++i) {
      if (i > 0) terms += ',';
      terms += isee::json_string(r.terms[i].name);
      terms += ':';
      terms += isee::json_number(r.terms[i].value);
    }
    terms += '}';
    rec.terms_json = std::move(terms);
    rec.ticks = r.ticks;
    rec.worker = outcomes[t].worker;
    out.push_back(std::move(rec));
  }
  return out;
}

std::vector<TaskOutcome> evaluate_generation(Evolution& evo, RunEvaluator& evaluator, const TrialCombining& combining,
                                             const StopCheck& stop) {
  const auto tasks = evo.tasks();
  auto outcomes = evaluator.evaluate(tasks, stop);
  for (const auto& r : credited_results(tasks, outcomes, combining)) evo.submit(r);
  return outcomes;
}

GenerationStats run_generation(Evolution& evo, RunEvaluator& evaluator, const TrialCombining& combining) {
  evaluate_generation(evo, evaluator, combining);
  return evo.advance();
}

RunEnd run_generations(Evolution& evo, RunEvaluator& evaluator, const TrialCombining& combining, RunStore& store,
                       const Budget& budget, const RunHooks& hooks) {
  const double start = hooks.clock();
  std::uint64_t evaluations = store.evaluations_done();
  double best = store.best_task_fitness();
  for (;;) {
    if (budget_reached(budget, evo.generation(), evaluations, hooks.clock() - start, best)) return RunEnd::Budget;
    if (hooks.stop_requested && hooks.stop_requested()) return RunEnd::Stopped;
    const double t0 = hooks.clock();
    const auto tasks = evo.tasks();
    std::vector<TaskOutcome> outcomes;
    try {
      outcomes = evaluate_generation(evo, evaluator, combining, hooks.stop_evaluation);
    } catch (const EvaluationCancelled&) {
      for (const auto& e : evaluator.drain_events()) store.add_event(evo.generation(), e.kind, e.text);
      return RunEnd::Stopped;
    }
    for (const auto& e : evaluator.drain_events()) store.add_event(evo.generation(), e.kind, e.text);
    const auto records = evaluation_records(tasks, outcomes, evo.state().populations);
    const GenerationStats stats = evo.advance();
    const double wall = hooks.clock() - t0;
    store.save_generation(stats, records, evo.state(), wall);
    evaluations += tasks.size();
    for (const auto& r : records) best = std::max(best, r.fitness);
    if (hooks.on_generation)
      hooks.on_generation(
          RunProgress{stats, evaluations, wall, wall > 0 ? static_cast<double>(tasks.size()) / wall : 0});
  }
}

}  // namespace evosun
