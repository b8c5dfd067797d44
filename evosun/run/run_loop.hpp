#pragma once
// The generation loop of a run with its persistence: evaluate, advance, checkpoint (one
// transaction per generation), until the budget is reached or a stop is requested. A stop in the
// middle of a generation discards that generation's partial work: the run continues from the
// last checkpoint, so the outcome is the same as without the stop.
#include <functional>

#include "evosun/config/experiment.hpp"
#include "evosun/core/evolution.hpp"
#include "evosun/run/inline_evaluator.hpp"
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
  std::function<bool()> stop_requested;  // polled between ticks
  std::function<void(const RunProgress&)> on_generation;
};

// True when `budget` is used up for a run at this point.
bool budget_reached(const Budget& budget, std::uint64_t generations_done, std::uint64_t evaluations_done,
                    double session_time_s);

RunEnd run_generations(Evolution& evolution, RunEvaluator& evaluator, RunStore& store, const Budget& budget,
                       const RunHooks& hooks);

}  // namespace evosun
