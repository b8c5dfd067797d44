#pragma once
// What one seed's run of an experiment produced, measured as a paper reports it (isee replicate):
// the wall time and evaluations to its first gait, the best gait at the budget, its size. The
// best controller of every k-th generation is run on the test course with the robustness
// randomisation (`runs` runs); a gait is a controller that walks at least `min_speed_cm_s` there,
// straight (drift at most `max_drift_deg_per_m`), and passes every check of `isee gait`.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evosun/store/run_store.hpp"
#include "isee/analysis/net_size.hpp"
#include "isee/cli/course.hpp"

namespace isee::cli {

struct ReplicateOptions {
  unsigned every = 10;                // sample the best of every k-th generation (and the last)
  unsigned runs = 4;                  // course runs per sampled generation (randomised)
  unsigned final_runs = 10;           // course runs of the best gait, nominal and randomised
  double mass = 0.1, strength = 0.2;  // the randomisation of "randomised"
  double min_speed_cm_s = 30;
  double max_drift_deg_per_m = 10;
  std::optional<std::uint64_t> generations;  // measure only generations below this (an equal budget)
  bool operator==(const ReplicateOptions&) const = default;
};

struct SampledGeneration {
  std::uint64_t generation = 0;
  double speed_cm_s = 0;  // randomised mean over `runs`
  double drift_deg_per_m = 0;
  std::optional<bool> gait;  // isee gait passed; unset: not checked (too slow to matter)
};

struct GaitAt {
  std::uint64_t generation = 0;
  std::uint64_t evaluations = 0;  // up to and including that generation
  double wall_s = 0;              // evolution time to it (sum of the generations' wall times)
  double speed_cm_s = 0;          // randomised mean over `runs`
};

struct BestGait {
  GaitAt at;
  CourseSummary nominal, randomised;  // final_runs runs each
  analysis::NetSize size;
};

struct SeedReport {
  std::uint64_t seed = 0;
  std::uint64_t generations = 0, evaluations = 0;
  double wall_s = 0;
  std::optional<GaitAt> first;   // the first sampled generation with a gait
  std::optional<BestGait> best;  // the fastest gait of the sampled generations
  std::vector<SampledGeneration> sampled;
};

// Measures the run in `store`. Throws isee::InputError for a run without generations.
SeedReport measure_seed_run(evosun::RunStore& store, const ReplicateOptions& options);

}  // namespace isee::cli
