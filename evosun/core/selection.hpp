#pragma once
// ENS3 selection S (thesis eq. 2.3; ISEE Population.selection): a soft-max of each individual's
// distance to the best, scaled by the standard deviation, sets its expected offspring b_i; the
// offspring count is Poisson(b_i). docs/ens3.md "Selection" gives the equations.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "evosun/core/ens3_params.hpp"
#include "evosun/core/genome.hpp"
#include "evosun/core/population.hpp"

namespace evosun {

// P = fitness - cost_neuron * (hidden neurons) - cost_synapse * (synapses).
double system_fitness(double fitness, const Genome& genome, const Ens3Params& params);

struct Candidate {
  IndividualId id = 0;
  double system_fitness = 0.0;  // P_i, finite
};

// Indices into `candidates`, best first: P descending, ties by the lower id.
std::vector<std::size_t> best_first(std::span<const Candidate> candidates);

// b_i = N exp(-gamma (P_max - P_i) / sigma) / sum_j exp(-gamma (P_max - P_j) / sigma), sigma the
// sample standard deviation (n - 1) of P; every b_i = N / n when n == 1 or sigma == 0.
std::vector<double> birth_rates(std::span<const Candidate> candidates, const Ens3Params& params);

// Parents + offspring of the next generation: individuals with count >= 1 plus all counts.
std::size_t next_generation_size(std::span<const std::size_t> counts);

// Brings next_generation_size(counts) into [min_size, max_size], deterministically:
//  too large: the worst individual with a count above its floor loses one offspring, repeatedly
//             (floor 1 for the keep_best best, else 0; an individual left with 0 dies);
//  too small: the best individual gains one offspring, repeatedly.
// Requires validation_errors(params) to be empty.
void enforce_size_bounds(std::span<const Candidate> candidates, std::vector<std::size_t>& counts,
                         const Ens3Params& params);

// The complete selection of one population in one generation: count_i ~ Poisson(b_i) from the
// stream derive_seed(run_seed, {Selection, generation, population_index, id_i}), then the
// keep_best best get at least 1, then enforce_size_bounds.
std::vector<std::size_t> select_offspring_counts(std::span<const Candidate> candidates, const Ens3Params& params,
                                                 std::uint64_t run_seed, std::uint64_t generation,
                                                 std::uint64_t population_index);

}  // namespace evosun
