// Stage 6 of hinton::evaluate: a task's trials become its one result.
#include "hinton/eval/episode_batch.hpp"

namespace hinton::detail {

EvalResult combine_task(const EpisodeBatch& b, std::size_t i, double wall_time_s) {
  EvalResult res;
  const auto& a = b.accounts[i];
  res.task_id = b.tasks[i].task_id;
  res.ticks = a.ticks;
  res.wall_time_s = wall_time_s;
  if (!a.error.empty()) {
    res.status = EvalStatus::Error;
    res.error = a.error;
    return res;
  }
  if (a.aborted) {
    res.status = EvalStatus::Aborted;
    return res;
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
  return res;
}

std::vector<EvalResult> combine_trials(const EpisodeBatch& b, double wall_time_s) {
  std::vector<EvalResult> results;
  results.reserve(b.tasks.size());
  for (std::size_t i = 0; i < b.tasks.size(); ++i) results.push_back(combine_task(b, i, wall_time_s));
  return results;
}

void report_if_done(EpisodeBatch& b, std::size_t i) {
  auto& a = b.accounts[i];
  if (!b.options.on_result || a.reported || a.cancelled || a.trials_left > 0) return;
  a.reported = true;
  // Its wall time: from joining the evaluation to its last trial (its trials ran among others').
  b.options.on_result(combine_task(b, i, b.options.clock ? b.options.clock() - a.joined_s : 0.0));
}

}  // namespace hinton::detail
