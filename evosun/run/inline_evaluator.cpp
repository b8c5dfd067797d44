#include "evosun/run/inline_evaluator.hpp"

#include <stdexcept>

namespace evosun {

InlineEvaluator::InlineEvaluator(hinton::SimPort& port, hinton::EvalSpec spec)
    : lanes_{&port}, spec_(std::move(spec)) {}

InlineEvaluator::InlineEvaluator(std::vector<hinton::SimPort*> lanes, hinton::EvalSpec spec)
    : lanes_(std::move(lanes)), spec_(std::move(spec)) {
  if (lanes_.empty()) throw std::invalid_argument("InlineEvaluator: no lane");
}

std::vector<TaskOutcome> InlineEvaluator::evaluate(std::span<const EvalTask> tasks, const StopCheck& stop) {
  std::vector<hinton::EvalTask> ht;
  ht.reserve(tasks.size());
  for (const auto& t : tasks) ht.push_back(to_hinton_task(t, spec_));
  hinton::EvaluateOptions options;
  options.cancelled = stop;
  std::vector<TaskOutcome> out;
  out.reserve(tasks.size());
  for (auto& r : hinton::evaluate_in_lanes(ht, lanes_, options)) {
    if (r.status == hinton::EvalStatus::Aborted) throw EvaluationCancelled();
    out.push_back(TaskOutcome{std::move(r), "inline"});
  }
  return out;
}

}  // namespace evosun
