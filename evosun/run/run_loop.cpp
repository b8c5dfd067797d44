#include "evosun/run/run_loop.hpp"

namespace evosun {

bool budget_reached(const Budget& b, std::uint64_t generations, std::uint64_t evaluations, double time_s) {
  return (b.generations && generations >= *b.generations) || (b.evaluations && evaluations >= *b.evaluations) ||
         (b.time_s && time_s >= *b.time_s);
}

RunEnd run_generations(Evolution& evo, RunEvaluator& evaluator, RunStore& store, const Budget& budget,
                       const RunHooks& hooks) {
  const double start = hooks.clock();
  std::uint64_t evaluations = store.evaluations_done();
  for (;;) {
    if (budget_reached(budget, evo.generation(), evaluations, hooks.clock() - start)) return RunEnd::Budget;
    if (hooks.stop_requested && hooks.stop_requested()) return RunEnd::Stopped;
    const double t0 = hooks.clock();
    const auto tasks = evo.tasks();
    std::vector<EvalResult> results;
    try {
      results = evaluator.evaluate(tasks);
    } catch (const EvaluationCancelled&) {
      for (const auto& e : evaluator.drain_events()) store.add_event(evo.generation(), e.kind, e.text);
      return RunEnd::Stopped;
    }
    for (const auto& e : evaluator.drain_events()) store.add_event(evo.generation(), e.kind, e.text);
    for (const auto& r : results) evo.submit(r);
    const auto records = evaluator.records(evo.state().populations);
    const GenerationStats stats = evo.advance();
    const double wall = hooks.clock() - t0;
    store.save_generation(stats, records, evo.state(), wall);
    evaluations += tasks.size();
    if (hooks.on_generation)
      hooks.on_generation(
          RunProgress{stats, evaluations, wall, wall > 0 ? static_cast<double>(tasks.size()) / wall : 0});
  }
}

}  // namespace evosun
