#pragma once
// The plain values around an ENS3 run: its configuration, its complete state (what a checkpoint
// saves; equal states continue bit-identically), evaluation tasks/results and generation stats.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "evosun/core/blueprint.hpp"
#include "evosun/core/ens3_params.hpp"
#include "evosun/core/pairing.hpp"
#include "evosun/core/population.hpp"

namespace evosun {

// Trial seeds of the evaluations (ISEE sends one seed per generation, the same for everybody):
//   Shared:   derive_seed(run_seed, {TrialSeed, generation, trial}) for every group;
//   PerGroup: derive_seed(run_seed, {TrialSeed, generation, trial, group index + 1}), i.e. each
//             group (with Best pairing: each individual) meets its own conditions.
enum class TrialSeeding : std::uint8_t { Shared, PerGroup };

std::string_view seeding_name(TrialSeeding seeding);               // "shared", "per_group"
std::optional<TrialSeeding> parse_seeding(std::string_view name);  // inverse

// Thrown for an invalid configuration or state; the message lists every problem, one per line.
struct ConfigError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct PopulationSetup {
  std::string name;  // unique, non-empty
  Ens3Params params;
  std::vector<Genome> start;  // >= 1: the empty network (inputs + outputs only) or start networks
  bool operator==(const PopulationSetup&) const = default;
};

struct EvolutionConfig {
  std::vector<PopulationSetup> populations;
  Blueprint blueprint;  // no instances = one_instance_per_population
  PairingPolicy pairing = PairingPolicy::Best;
  std::size_t trials = 1;  // evaluations of every group per generation (>= 1)
  TrialSeeding seeding = TrialSeeding::Shared;
  bool operator==(const EvolutionConfig&) const = default;
};

// Every problem of the configuration (params, start networks against their limits, blueprint,
// an assembly of each population's start networks with the others' first), one message each.
std::vector<std::string> config_errors(const EvolutionConfig& config);

using TaskId = std::uint64_t;

struct EvolutionState {
  std::uint64_t run_seed = 0;
  std::uint64_t generation = 0;  // index of the generation being evaluated
  Blueprint blueprint;
  PairingPolicy pairing = PairingPolicy::Best;
  std::size_t trials = 1;
  TrialSeeding seeding = TrialSeeding::Shared;
  std::vector<Population> populations;
  // Per population: the best individual of the previous generation (generation 0: the first
  // member), the partner of PairingPolicy::Best. Kept as a copy since it may have died since.
  std::vector<Individual> partners;
  TaskId first_task_id = 0;                    // task ids of this generation: first_task_id + k
  std::vector<std::optional<double>> results;  // fitness by k = task id - first_task_id
  bool operator==(const EvolutionState&) const = default;
};

// Consistency of a saved state (what Evolution(EvolutionState) checks before resuming): every
// population valid and non-empty, unique ids below next_id, valid genomes and params, one partner
// per population, a blueprint that fits. (The number of result slots is checked by Evolution.)
std::vector<std::string> state_errors(const EvolutionState& state);

struct EvalTask {
  TaskId id = 0;
  std::uint64_t generation = 0;
  std::vector<GroupMember> members;  // one per population, in population order
  Genome network;                    // the assembled controller
  std::uint32_t trial = 0;           // 0 .. trials - 1
  std::uint64_t seed = 0;            // trial seed (TrialSeeding)
  bool operator==(const EvalTask&) const = default;
};

struct EvalResult {
  TaskId task = 0;
  double fitness = 0.0;  // output performance, finite
  bool operator==(const EvalResult&) const = default;
};

struct PopulationStats {
  std::string name;
  std::size_t size = 0;  // members evaluated in this generation
  Individual best;       // highest system fitness, ties: lowest id
  double mean_fitness = 0.0;
  double mean_system_fitness = 0.0;
  std::size_t best_hidden = 0;    // hidden neurons of the best
  std::size_t best_synapses = 0;  // synapses of the best
  std::size_t next_size = 0;      // members of the next generation
  bool operator==(const PopulationStats&) const = default;
};

struct GenerationStats {
  std::uint64_t generation = 0;  // the generation just evaluated
  std::vector<PopulationStats> populations;
  std::vector<Population> evaluated;  // every member with its fitness, for logs/stores
  bool operator==(const GenerationStats&) const = default;
};

}  // namespace evosun
