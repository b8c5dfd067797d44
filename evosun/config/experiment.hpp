#pragma once
// An experiment: everything a run is a pure function of, besides its seed. Loaded from YAML
// (experiments/*.yaml; schema in docs/experiments.md); every unknown key or bad value is an
// isee::InputError naming the key, the file and the line.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "evosun/core/evolution_state.hpp"
#include "hinton/eval/evaluate.hpp"

namespace evosun {

// When a run stops by itself; all unset = it runs until halted.
struct Budget {
  std::optional<std::uint64_t> generations;  // generations evaluated
  std::optional<std::uint64_t> evaluations;  // tasks evaluated
  std::optional<double> time_s;              // wall time of this process
  // An evaluation (one group, one trial) scored at least this: the task is solved (e.g. 100,000
  // steps of pole balancing). Checked after every generation, so deterministic like `generations`.
  std::optional<double> fitness;
  bool operator==(const Budget&) const = default;
};

struct Experiment {
  std::string robot = "aibo";  // robot the simulators must describe
  std::uint64_t seed = 1;
  Budget budget;
  EvolutionConfig evolution;
  hinton::EvalSpec evaluation;  // trial_seeds come from each task; combine = how trials make a fitness
  unsigned workers = 2;         // default worker count of `isee run`
  bool operator==(const Experiment&) const = default;
};

// Parses YAML text; `origin` names it in error messages (a file path). With load_networks false
// the start networks are not read (a resumed run has them in its checkpoint) and populations keep
// empty start lists.
Experiment parse_experiment(const std::string& yaml_text, const std::string& origin,
                            const std::filesystem::path& base_dir, bool load_networks = true);

// Reads and parses a file; start networks are resolved relative to the file, then data_dir().
Experiment load_experiment(const std::filesystem::path& path);

}  // namespace evosun
