#include "evosun/core/cmaes_population.hpp"

#include <algorithm>
#include <stdexcept>
#include <unordered_map>

#include "common/rng.hpp"
#include "evosun/core/cmaes_search.hpp"

namespace evosun {
namespace {

// Each parameter searches [start - range, start + range], within its limit.
SearchSpec spec_of(const Genome& start, const Ens3Params& p, std::uint64_t seed) {
  SearchSpec s;
  s.start = genome_parameters(start);
  const std::size_t weights = start.synapses.size();
  std::unordered_map<std::uint32_t, const hinton::Neuron*> by_id;
  for (const auto& n : start.neurons) by_id.emplace(n.id, &n);
  for (std::size_t i = 0; i < s.start.size(); ++i) {
    const double limit = i < weights ? weight_limit(*by_id.at(start.synapses[i].source), p) : p.limit_bias;
    const double v = std::clamp(s.start[i], -limit, limit);
    s.start[i] = v;
    s.lower.push_back(std::max(-limit, v - p.cmaes_range));
    s.upper.push_back(std::min(limit, v + p.cmaes_range));
  }
  s.population = static_cast<unsigned>(p.target_size);
  s.sigma0 = p.cmaes_sigma;
  s.seed = seed;
  return s;
}

Population with_candidates(Population pop, const Genome& structure, CmaesSearch& search, std::uint64_t generation) {
  pop.members.clear();
  for (const auto& x : search.ask()) {
    Individual ind;
    ind.id = pop.next_id++;
    ind.genome = with_parameters(structure, x);
    ind.born = generation;
    pop.members.push_back(std::move(ind));
  }
  pop.search_state = search.state();
  return pop;
}

}  // namespace

std::vector<double> genome_parameters(const Genome& g) {
  std::vector<double> v;
  for (const auto& s : g.synapses) v.push_back(s.weight);
  for (const auto& n : g.neurons)
    if (n.role != hinton::Role::Input) v.push_back(n.bias);
  return v;
}

Genome with_parameters(const Genome& g, const std::vector<double>& values) {
  Genome out = g;
  std::size_t k = 0;
  for (auto& s : out.synapses) s.weight = values.at(k++);
  for (auto& n : out.neurons)
    if (n.role != hinton::Role::Input) n.bias = values.at(k++);
  if (k != values.size()) throw std::invalid_argument("with_parameters: more values than the genome has parameters");
  return out;
}

Population make_cmaes_population(std::string name, const Ens3Params& params, const Genome& start,
                                 std::uint64_t run_seed, std::uint64_t population_index) {
  const auto seed = isee::derive_seed(
      run_seed, {static_cast<std::uint64_t>(isee::Stream::Variation), population_index, 0x636d61657355});  // "cmaesU"
  CmaesSearch search(spec_of(start, params, seed));
  Population pop{std::move(name), params, {}, 1, {}};
  return with_candidates(std::move(pop), start, search, 0);
}

Population next_cmaes_population(const Population& evaluated, const std::vector<double>& scores,
                                 std::uint64_t generation) {
  if (evaluated.members.empty()) throw std::logic_error("next_cmaes_population: no members");
  CmaesSearch search(evaluated.search_state, {});
  search.tell(scores);
  return with_candidates(evaluated, evaluated.members.front().genome, search, generation);
}

}  // namespace evosun
