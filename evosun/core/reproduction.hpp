#pragma once
// ENS3 reproduction (ISEE Population.reproduction): survivors are kept unchanged and copied;
// only the copies are varied.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "evosun/core/population.hpp"

namespace evosun {

// The members of the next generation: every member with count_i > 0 is kept (age + 1, fitness
// cleared), immediately followed by count_i offspring. Offspring get consecutive ids from
// next_id, age 0, parent = the member's id, born = `generation`, and a genome varied (vary())
// with the stream derive_seed(run_seed, {Variation, generation, population_index, offspring id}).
// `generation` is the one the offspring belong to. counts.size() == members.size().
Population reproduce(const Population& population, std::span<const std::size_t> counts, std::uint64_t run_seed,
                     std::uint64_t generation, std::uint64_t population_index);

// Generation 0 of a population from its start networks (ISEE: the empty structure, or networks
// from files). A fully frozen population keeps just the start networks; otherwise the
// target_size offspring are spread over the start networks as evenly as possible (the first ones
// get one more), enforce_size_bounds is applied to these counts as if all start networks were
// equally fit, and every start network stays as an age-0 parent, even one left without offspring.
Population make_start_population(std::string name, const Ens3Params& params, const std::vector<Genome>& start,
                                 std::uint64_t run_seed, std::uint64_t population_index);

}  // namespace evosun
