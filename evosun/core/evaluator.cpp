#include "evosun/core/evaluator.hpp"

#include <stdexcept>
#include <string>

namespace evosun {

GenerationStats run_generation(Evolution& evolution, Evaluator& evaluator) {
  const std::vector<EvalTask> tasks = evolution.tasks();
  for (const EvalResult& r : evaluator.evaluate(tasks)) evolution.submit(r);
  if (const auto missing = evolution.missing_tasks(); !missing.empty())
    throw std::runtime_error("evaluator left " + std::to_string(missing.size()) + " of " +
                             std::to_string(tasks.size()) + " tasks without a result, first task " +
                             std::to_string(missing.front()));
  return evolution.advance();
}

}  // namespace evosun
