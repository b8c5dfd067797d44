#pragma once
// InlineEvaluator: evaluates evosun tasks with hinton's closed loop on a SimPort in this process
// (yars in process for `isee run --inline` and the tests). The farm evaluator produces the same
// outcomes for the same tasks: both build hinton tasks with to_hinton_task.
#include "evosun/run/run_evaluator.hpp"

namespace evosun {

class InlineEvaluator final : public RunEvaluator {
 public:
  InlineEvaluator(hinton::SimPort& port, hinton::EvalSpec spec);
  // Several lanes (hinton::evaluate_in_lanes): a port, and a thread, for each.
  InlineEvaluator(std::vector<hinton::SimPort*> lanes, hinton::EvalSpec spec);

  using RunEvaluator::evaluate;
  std::vector<TaskOutcome> evaluate(std::span<const EvalTask> tasks, const StopCheck& stop) override;

  void set_spec(hinton::EvalSpec spec) { spec_ = std::move(spec); }

 private:
  std::vector<hinton::SimPort*> lanes_;
  hinton::EvalSpec spec_;
};

}  // namespace evosun
