#pragma once
// Evaluations to solve a task (isee solve): how long one seed's run took until an evaluation (one
// group, one trial) reached the experiment's budget.fitness, counting every evaluation the run
// made up to and including the generation of the first solver (the whole generation: the farm
// ran all of it), as the neuroevolution literature counts evaluations to solve.
#include <cstdint>
#include <optional>
#include <string>

#include "evosun/store/run_store.hpp"
#include "isee/analysis/net_size.hpp"

namespace isee::cli {

struct Solved {
  std::uint64_t generation = 0;   // the first generation with a solver (0-based)
  std::uint64_t evaluations = 0;  // up to and including it
  double wall_s = 0;              // evolution time to it (sum of the generations' wall times)
  std::string solver;             // "population:id" of the solving group's first credited member
  analysis::NetSize size;         // that member's network
};

struct SolveReport {
  std::uint64_t seed = 0;
  std::uint64_t generations = 0, evaluations = 0;  // of the whole run
  double wall_s = 0;
  double best_fitness = 0;       // the best evaluation of the run
  std::optional<Solved> solved;  // unset: not solved within the run's budget
};

// Measures the run in `store` against `target`. Throws isee::InputError for a run without
// generations.
SolveReport measure_solve(evosun::RunStore& store, double target);

}  // namespace isee::cli
