#include "evosun/run/run_evaluator.hpp"

#include <cmath>

namespace evosun {

hinton::EvalTask to_hinton_task(const EvalTask& task, const hinton::EvalSpec& spec) {
  hinton::EvalTask t;
  t.task_id = task.id;
  t.network = task.network;
  t.spec = spec;
  t.spec.trial_seeds = {task.seed};
  return t;
}

std::vector<EvalResult> credited_results(std::span<const EvalTask> tasks, std::span<const TaskOutcome> outcomes,
                                         const TrialCombining& combining) {
  if (outcomes.size() != tasks.size())
    throw std::runtime_error("evaluator returned " + std::to_string(outcomes.size()) + " outcomes for " +
                             std::to_string(tasks.size()) + " tasks");
  // ENS3 credits the mean over an individual's tasks; a sum over trials is that mean times trials.
  const double scale = combining.combine == hinton::Combine::Sum ? static_cast<double>(combining.trials) : 1.0;
  std::vector<EvalResult> out;
  out.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    const EvalTask& task = tasks[i];
    const hinton::EvalResult& r = outcomes[i].result;
    if (r.task_id != task.id)
      throw std::runtime_error("evaluator answered task " + std::to_string(r.task_id) + " in the place of task " +
                               std::to_string(task.id));
    if (r.status == hinton::EvalStatus::Error || r.status == hinton::EvalStatus::Aborted)
      throw std::runtime_error("task " + std::to_string(task.id) + " of generation " + std::to_string(task.generation) +
                               " could not be evaluated (" + std::string(hinton::eval_status_name(r.status)) +
                               "): " + r.error);
    if (!std::isfinite(r.fitness))
      throw std::runtime_error("task " + std::to_string(task.id) + " produced a non-finite fitness");
    out.push_back(EvalResult{task.id, combining.combine == hinton::Combine::Sum ? r.fitness * scale : r.fitness});
  }
  return out;
}

}  // namespace evosun
