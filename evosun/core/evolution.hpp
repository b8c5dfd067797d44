#pragma once
// The ENS3 driver shared by the evosun server, the tests and in-process runs. It knows
// populations and tasks, never how tasks are evaluated (pagmo's algorithm/bfe split):
//
//   Evolution evo(config, seed);
//   for (;;) {
//     for (const EvalTask& t : evo.tasks()) send(t);   // any transport, any number of workers
//     while (!evo.generation_complete()) evo.submit(receive());  // any order
//     GenerationStats s = evo.advance();               // selection + reproduction + variation
//   }
//
// One generation: evaluate all members (parents are re-evaluated: trial seeds change per
// generation), then select over parents and offspring together, then reproduce and vary.
// Results are attached by task id, so the outcome does not depend on arrival order or worker
// count. The whole state is the plain value state(); Evolution(state) resumes bit-identically.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "evosun/core/evolution_state.hpp"

namespace evosun {

class Evolution {
 public:
  // Generation 0 from the start networks. Throws ConfigError listing all config_errors().
  Evolution(const EvolutionConfig& config, std::uint64_t run_seed);
  // Resumes a saved state. Throws ConfigError if the state is inconsistent.
  explicit Evolution(EvolutionState state);

  const EvolutionState& state() const { return state_; }
  std::uint64_t generation() const { return state_.generation; }

  std::size_t task_count() const { return state_.results.size(); }
  // The evaluation tasks of the current generation, ordered by id (group, then trial).
  std::vector<EvalTask> tasks() const;
  EvalTask task(TaskId id) const;  // throws std::out_of_range for an id not of this generation

  // Records a result. Returns false (and changes nothing) for a task that already has one, so
  // a duplicate (e.g. a retried lease) is harmless; the first value counts. Throws
  // std::out_of_range for an unknown task id and std::invalid_argument for non-finite fitness.
  bool submit(const EvalResult& result);
  bool generation_complete() const;
  std::vector<TaskId> missing_tasks() const;

  // Selection, reproduction and variation once every task has a result (std::logic_error
  // otherwise). Returns the stats of the generation just evaluated and moves to the next one.
  GenerationStats advance();

  // New parameters for a population (std::out_of_range for an unknown name, ConfigError for
  // invalid params). They take effect at the next advance(): costs, selection, variation.
  // Lower limits stop insertions but never prune existing networks.
  void set_params(std::string_view population, const Ens3Params& params);
  std::size_t population_index(std::string_view name) const;  // std::out_of_range if unknown

 private:
  void regroup();  // groups_ from state_, after any change of members
  // With Alternating pairing: the one population that takes its new best as partner after the
  // current generation; nullopt = every population does (Best, Index, nothing evolving).
  std::optional<std::size_t> alternating_partner_turn() const;

  EvolutionState state_;
  std::vector<Group> groups_;  // derived from state_ (not part of it)
};

}  // namespace evosun
