// Stage 6 of hinton::evaluate: a task's trials become its one result.
#include "hinton/eval/episode_batch.hpp"

namespace hinton::detail {

std::vector<EvalResult> combine_trials(const EpisodeBatch& b, double wall_time_s) {
  std::vector<EvalResult> results(b.tasks.size());
  for (std::size_t i = 0; i < b.tasks.size(); ++i) {
    auto& res = results[i];
    const auto& a = b.accounts[i];
    res.task_id = b.tasks[i].task_id;
    res.ticks = a.ticks;
    res.wall_time_s = wall_time_s;
    if (!a.error.empty()) {
      res.status = EvalStatus::Error;
      res.error = a.error;
      continue;
    }
    if (a.aborted) {
      res.status = EvalStatus::Aborted;
      continue;
    }
    res.status = a.fell ? EvalStatus::Fell : EvalStatus::Ok;
    const double n = static_cast<double>(a.trial_fitness.size());
    const bool mean = b.tasks[i].spec.combine == Combine::Mean;
    double total = 0.0;
    for (double f : a.trial_fitness) total += f;
    res.fitness = mean ? total / n : total;
    res.trial_fitness = a.trial_fitness;
    for (std::size_t t = 0; t < b.prepared[i].terms.size(); ++t) {
      double v = 0.0;
      for (const auto& tt : a.trial_terms) v += tt[t];
      res.terms.push_back(TermResult{term_label(b.prepared[i].terms[t].term), mean ? v / n : v});
    }
  }
  return results;
}

}  // namespace hinton::detail
