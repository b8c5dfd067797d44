#include "evosun/run/inline_evaluator.hpp"

#include "common/json_text.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace evosun {

hinton::EvalTask to_hinton_task(const EvalTask& task, const hinton::EvalSpec& spec) {
  hinton::EvalTask t;
  t.task_id = task.id;
  t.network = task.network;
  t.spec = spec;
  t.spec.trial_seeds = {task.seed};
  return t;
}

EvalResult to_evosun_result(const EvalTask& task, const hinton::EvalResult& r, bool sum_trials, std::size_t trials) {
  if (r.status == hinton::EvalStatus::Error || r.status == hinton::EvalStatus::Aborted)
    throw std::runtime_error("task " + std::to_string(task.id) + " of generation " + std::to_string(task.generation) +
                             " could not be evaluated (" + std::string(hinton::eval_status_name(r.status)) +
                             "): " + r.error);
  if (!std::isfinite(r.fitness))
    throw std::runtime_error("task " + std::to_string(task.id) + " produced a non-finite fitness");
  // ENS3 credits the mean over an individual's tasks; a sum over trials is that mean times trials.
  return EvalResult{task.id, sum_trials ? r.fitness * static_cast<double>(trials) : r.fitness};
}

TaskRecord evaluation_record(const EvalTask& task, const hinton::EvalResult& r,
                             const std::vector<Population>& populations, const std::string& worker) {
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
  rec.terms_json = "{";
  for (std::size_t i = 0; i < r.terms.size(); ++i)
    rec.terms_json += (i ? "," : "") + isee::json_string(r.terms[i].name) + ":" + isee::json_number(r.terms[i].value);
  rec.terms_json += "}";
  rec.ticks = r.ticks;
  rec.worker = worker;
  return rec;
}

InlineEvaluator::InlineEvaluator(hinton::SimPort& port, hinton::EvalSpec spec, bool sum_trials, std::size_t trials)
    : port_(port), spec_(std::move(spec)), sum_trials_(sum_trials), trials_(trials) {}

std::vector<EvalResult> InlineEvaluator::evaluate(std::span<const EvalTask> tasks) {
  std::vector<hinton::EvalTask> ht;
  ht.reserve(tasks.size());
  for (const auto& t : tasks) ht.push_back(to_hinton_task(t, spec_));
  last_tasks_.assign(tasks.begin(), tasks.end());
  hinton::EvaluateOptions options;
  options.cancelled = cancelled_;
  last_results_ = hinton::evaluate(ht, port_, options);
  for (const auto& r : last_results_)
    if (r.status == hinton::EvalStatus::Aborted) throw EvaluationCancelled();
  std::vector<EvalResult> out;
  out.reserve(tasks.size());
  for (std::size_t i = 0; i < tasks.size(); ++i)
    out.push_back(to_evosun_result(tasks[i], last_results_[i], sum_trials_, trials_));
  return out;
}

std::vector<TaskRecord> InlineEvaluator::records(const std::vector<Population>& populations) const {
  std::vector<TaskRecord> out;
  for (std::size_t i = 0; i < last_tasks_.size(); ++i)
    out.push_back(evaluation_record(last_tasks_[i], last_results_[i], populations, "inline"));
  return out;
}

}  // namespace evosun
