#pragma once
// The evaluation boundary of a run (pagmo's bfe): a RunEvaluator turns a generation's tasks into
// outcomes and keeps nothing of them. The in-process evaluator (InlineEvaluator) and the farm's
// (FarmEvaluator) implement it; the run loop turns outcomes into what ENS3 sees (credited_results,
// where trials are combined) and into the rows of the run database.
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "evosun/core/evolution.hpp"
#include "hinton/eval/evaluate.hpp"

namespace evosun {

// What one task produced: hinton's result (fitness, terms, ticks, status; task_id = the task's
// id) and who evaluated it ("inline", or the farm worker's id).
struct TaskOutcome {
  hinton::EvalResult result;
  std::string worker;
};

// Polled by an evaluator while it works (between ticks, between messages): true = stop now.
using StopCheck = std::function<bool()>;

// Thrown by an evaluator whose evaluation was stopped: nothing of the generation is kept.
struct EvaluationCancelled : std::runtime_error {
  EvaluationCancelled() : std::runtime_error("evaluation cancelled") {}
};

// Something that happened on the way (a worker joining, a task reissued), for the run's events.
struct RunEvent {
  std::string kind;  // worker_join, worker_left, task_reissued, bad_result, ...
  std::string text;
};

class RunEvaluator {
 public:
  virtual ~RunEvaluator() = default;
  // One outcome per task, in task order. Throws EvaluationCancelled once `stop` returns true.
  virtual std::vector<TaskOutcome> evaluate(std::span<const EvalTask> tasks, const StopCheck& stop) = 0;
  std::vector<TaskOutcome> evaluate(std::span<const EvalTask> tasks) { return evaluate(tasks, StopCheck{}); }
  // Events since the last call.
  virtual std::vector<RunEvent> drain_events() { return {}; }
  // A note for the progress line, e.g. "3 workers".
  virtual std::string progress_note() const { return {}; }
  // Runs `work` (the caller's own, in process: isee tune's gait checks) and returns when it has;
  // an evaluator with peers keeps serving them meanwhile, so that workers do not take its silence
  // for a dead server. Rethrows what `work` threw.
  virtual void while_idle(const std::function<void()>& work) { work(); }
};

// The hinton task of an evosun task: its assembled network and the experiment's evaluation spec,
// with the task's own trial seed (evosun makes one task per trial).
hinton::EvalTask to_hinton_task(const EvalTask& task, const hinton::EvalSpec& spec);

// How an individual's trials make its fitness: ENS3 credits the mean over an individual's tasks
// (one per trial); `Sum` makes that the sum over its trials.
struct TrialCombining {
  hinton::Combine combine = hinton::Combine::Mean;
  std::size_t trials = 1;
};

// The results ENS3 is given for outcomes (one per task, same order). Throws std::runtime_error
// naming the task for an outcome that failed (error, aborted) or has a non-finite fitness.
std::vector<EvalResult> credited_results(std::span<const EvalTask> tasks, std::span<const TaskOutcome> outcomes,
                                         const TrialCombining& combining);

}  // namespace evosun
