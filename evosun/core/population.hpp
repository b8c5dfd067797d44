#pragma once
// Individuals and populations: plain, equality-comparable values (checkpoints compare equal).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "evosun/core/ens3_params.hpp"
#include "evosun/core/genome.hpp"

namespace evosun {

// Unique within a population for the whole run; 1, 2, 3, ... in order of birth (0 = none).
using IndividualId = std::uint64_t;

struct Individual {
  IndividualId id = 0;
  Genome genome;
  std::uint64_t age = 0;    // generations survived as a parent (offspring are born with age 0)
  IndividualId parent = 0;  // the individual it was copied from; 0 for a start network
  std::uint64_t born = 0;   // generation in which it was first evaluated
  // Set once the individual's generation is evaluated (mean over its credited tasks) and cleared
  // when it is carried over as a parent: every generation re-evaluates everybody (ISEE).
  std::optional<double> fitness;         // output performance reported by the evaluator
  std::optional<double> system_fitness;  // ranked fitness - costs (docs/ens3.md)
  // With fitness_memory > 0: the fitness it was ranked by in its last evaluated generation (the
  // running mix of its measurements); kept when it is carried over, unset for a newborn.
  std::optional<double> remembered_fitness;
  bool operator==(const Individual&) const = default;
};

struct Population {
  std::string name;
  Ens3Params params;
  std::vector<Individual> members;  // parents (in survival order) each followed by its offspring
  IndividualId next_id = 1;         // id of the next individual born
  // algorithm: cmaes: the CMA-ES search (evosun/core/cmaes_search.hpp state()), waiting for the
  // members' scores; empty for ENS3.
  std::string search_state;
  bool operator==(const Population&) const = default;
};

}  // namespace evosun
