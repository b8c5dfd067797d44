#pragma once
// InlineEvaluator: evaluates evosun tasks with hinton's closed loop on a SimPort in this process
// (yars in process for `isee run --inline` and the tests). The farm evaluator (ZeroMQ) produces
// the same results for the same tasks: both go through to_hinton_task and evaluation_record.
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

#include "evosun/core/evaluator.hpp"
#include "evosun/store/run_store.hpp"
#include "hinton/eval/evaluate.hpp"

namespace evosun {

// Thrown by an evaluator whose evaluation was cancelled (a stop request): nothing is submitted.
struct EvaluationCancelled : std::runtime_error {
  EvaluationCancelled() : std::runtime_error("evaluation cancelled") {}
};

// The hinton task of an evosun task: its assembled network, the experiment's evaluation spec
// with the task's trial seed.
hinton::EvalTask to_hinton_task(const EvalTask& task, const hinton::EvalSpec& spec);

// The fitness ENS3 sees (scaled by the trial count when trials are summed) and the row stored.
EvalResult to_evosun_result(const EvalTask& task, const hinton::EvalResult& result, bool sum_trials,
                            std::size_t trials);
TaskRecord evaluation_record(const EvalTask& task, const hinton::EvalResult& result,
                             const std::vector<Population>& populations, const std::string& worker);

// An Evaluator a run can record: what each task produced, what happened on the way (workers
// joining, tasks reissued), and a way to cancel an evaluation in progress.
struct RunEvent {
  std::string kind;  // worker_join, worker_dead, task_reissued, duplicate_result, ...
  std::string text;
};

class RunEvaluator : public Evaluator {
 public:
  // Rows for the run database of the last evaluate() call (needs the populations for names).
  virtual std::vector<TaskRecord> records(const std::vector<Population>& populations) const = 0;
  // Events since the last call.
  virtual std::vector<RunEvent> drain_events() { return {}; }
  // A note for the progress line, e.g. "3 workers".
  virtual std::string progress_note() const { return {}; }
  // Polled during evaluate(); when it returns true, evaluate() throws EvaluationCancelled.
  void set_cancel(std::function<bool()> cancelled) { cancelled_ = std::move(cancelled); }

 protected:
  std::function<bool()> cancelled_;
};

class InlineEvaluator final : public RunEvaluator {
 public:
  InlineEvaluator(hinton::SimPort& port, hinton::EvalSpec spec, bool sum_trials, std::size_t trials);

  std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks) override;
  std::vector<TaskRecord> records(const std::vector<Population>& populations) const override;

  void set_spec(hinton::EvalSpec spec) { spec_ = std::move(spec); }

 private:
  hinton::SimPort& port_;
  hinton::EvalSpec spec_;
  bool sum_trials_;
  std::size_t trials_;
  std::vector<EvalTask> last_tasks_;
  std::vector<hinton::EvalResult> last_results_;
};

}  // namespace evosun
