#pragma once
// The evaluation boundary (pagmo's bfe): an Evaluator turns tasks into results. Inline, threaded
// and ZeroMQ farm evaluators all implement it; the algorithm cannot tell them apart.
#include <span>
#include <vector>

#include "evosun/core/evolution.hpp"

namespace evosun {

struct Evaluator {
  virtual ~Evaluator() = default;
  // One result per task, in any order (results are matched by task id).
  virtual std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks) = 0;
};

// tasks() -> evaluator -> submit() -> advance(). Throws std::runtime_error naming the first
// missing task if the evaluator did not answer every task (submit's own errors pass through).
GenerationStats run_generation(Evolution& evolution, Evaluator& evaluator);

}  // namespace evosun
