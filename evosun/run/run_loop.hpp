#pragma once
// The generation loop of a run with its persistence: evaluate, advance, checkpoint (one
// transaction per generation), until the budget is reached or a stop is requested. A stop in the
// middle of a generation discards that generation's partial work: the run continues from the
// last checkpoint, so the outcome is the same as without the stop.
#include <functional>
#include <limits>

#include "evosun/config/experiment.hpp"
#include "evosun/core/evolution.hpp"
#include "evosun/run/run_evaluator.hpp"
#include "evosun/store/run_store.hpp"

namespace evosun {

struct RunProgress {
  const GenerationStats& stats;
  std::uint64_t evaluations_total = 0;  // tasks evaluated by the run, all sessions
  double generation_wall_s = 0;
  double evaluations_per_s = 0;  // of this generation
};

enum class RunEnd { Budget, Stopped };

struct RunHooks {
  std::function<double()> clock;         // seconds, monotonic
  std::function<bool()> stop_requested;  // polled before each generation
  StopCheck stop_evaluation;             // polled by the evaluator during a generation
  std::function<void(const RunProgress&)> on_generation;
};

// True when `budget` is used up for a run at this point; `best_fitness` is the best fitness of
// any evaluation so far (RunStore::best_task_fitness).
bool budget_reached(const Budget& budget, std::uint64_t generations_done, std::uint64_t evaluations_done,
                    double session_time_s, double best_fitness = -std::numeric_limits<double>::infinity());

// An experiment's trial combining: its evaluation's `combine` over `evolution.trials` trials.
TrialCombining trial_combining(const Experiment& experiment);

// The rows of the run database for a generation's outcomes (the evaluator's own fitness, not
// the credited one; `populations` name the members).
std::vector<TaskRecord> evaluation_records(std::span<const EvalTask> tasks, std::span<const TaskOutcome> outcomes,
                                           const std::vector<Population>& populations);

// Evaluates the current generation's tasks and submits what ENS3 is credited for them (the
// generation is then complete); returns the outcomes, in task order, for the records.
std::vector<TaskOutcome> evaluate_generation(Evolution& evolution, RunEvaluator& evaluator,
                                             const TrialCombining& combining, const StopCheck& stop = {});
// evaluate_generation, then advance(): one generation without a run database.
GenerationStats run_generation(Evolution& evolution, RunEvaluator& evaluator, const TrialCombining& combining);

RunEnd run_generations(Evolution& evolution, RunEvaluator& evaluator, const TrialCombining& combining, RunStore& store,
                       const Budget& budget, const RunHooks& hooks);

}  // namespace evosun
