#pragma once
// A population that CMA-ES varies (Ens3Params::algorithm = cmaes): its members are the current
// generation's candidates, each the start network with one vector of weights and biases; the
// structure never changes. Between generations the search's state waits in the population
// (search_state), so it is checkpointed with the rest and a run resumes bit-identically.
#include <cstdint>
#include <string>
#include <vector>

#include "evosun/core/population.hpp"

namespace evosun {

// What CMA-ES searches: every synapse weight in synapse order, then the bias of every neuron
// that is not an input, in neuron order.
std::vector<double> genome_parameters(const Genome& genome);
Genome with_parameters(const Genome& genome, const std::vector<double>& values);

// Generation 0: target_size candidates drawn around the start network.
Population make_cmaes_population(std::string name, const Ens3Params& params, const Genome& start,
                                 std::uint64_t run_seed, std::uint64_t population_index);

// The next generation's candidates, after the search is told `scores` (one per member, in member
// order; higher is better). `generation` is the next generation's index.
Population next_cmaes_population(const Population& evaluated, const std::vector<double>& scores,
                                 std::uint64_t generation);

}  // namespace evosun
