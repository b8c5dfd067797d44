#include "evosun/core/reproduction.hpp"

#include <stdexcept>

#include "common/rng.hpp"
#include "evosun/core/selection.hpp"
#include "evosun/core/variation.hpp"

namespace evosun {

Population reproduce(const Population& population, std::span<const std::size_t> counts, std::uint64_t run_seed,
                     std::uint64_t generation, std::uint64_t population_index) {
  if (counts.size() != population.members.size())
    throw std::logic_error("reproduce: one offspring count per member required");
  Population next{population.name, population.params, {}, population.next_id};
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] == 0) continue;
    const Individual& parent = population.members[i];
    Individual kept = parent;
    kept.age += 1;
    kept.fitness.reset();
    kept.system_fitness.reset();
    next.members.push_back(std::move(kept));
    for (std::size_t c = 0; c < counts[i]; ++c) {
      Individual child;
      child.id = next.next_id++;
      child.genome = parent.genome;
      child.parent = parent.id;
      child.born = generation;
      isee::Rng rng(isee::derive_seed(
          run_seed, {static_cast<std::uint64_t>(isee::Stream::Variation), generation, population_index, child.id}));
      vary(child.genome, population.params, rng);
      next.members.push_back(std::move(child));
    }
  }
  return next;
}

Population make_start_population(std::string name, const Ens3Params& params, const std::vector<Genome>& start,
                                 std::uint64_t run_seed, std::uint64_t population_index) {
  if (start.empty()) throw std::logic_error("make_start_population: no start network");
  Population seeds{std::move(name), params, {}, 1};
  for (const auto& genome : start) {
    Individual ind;
    ind.id = seeds.next_id++;
    ind.genome = genome;
    seeds.members.push_back(std::move(ind));
  }
  if (params.freeze == Freeze::Full) return seeds;
  const std::size_t k = start.size();
  std::vector<std::size_t> counts(k, params.target_size / k);
  for (std::size_t i = 0; i < params.target_size % k; ++i) ++counts[i];
  // All start networks count as equally fit: the bounds then favour the first ones.
  std::vector<Candidate> equal(k);
  for (std::size_t i = 0; i < k; ++i) equal[i] = {seeds.members[i].id, 0.0};
  enforce_size_bounds(equal, counts, params);
  // Reproduce one start network at a time so a start network without offspring still stays.
  Population first{seeds.name, params, {}, seeds.next_id};
  for (std::size_t i = 0; i < k; ++i) {
    Individual seed = seeds.members[i];
    if (counts[i] == 0) {
      first.members.push_back(std::move(seed));
      continue;
    }
    Population one{seeds.name, params, {std::move(seed)}, first.next_id};
    const std::size_t count[] = {counts[i]};
    Population born = reproduce(one, count, run_seed, 0, population_index);
    born.members.front().age = 0;  // the start network has not survived a selection yet
    for (auto& m : born.members) first.members.push_back(std::move(m));
    first.next_id = born.next_id;
  }
  return first;
}

}  // namespace evosun
