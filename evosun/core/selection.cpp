#include "evosun/core/selection.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/rng.hpp"

namespace evosun {

double system_fitness(double fitness, const Genome& genome, const Ens3Params& params) {
  return fitness - params.cost_neuron * static_cast<double>(count_hidden(genome)) -
         params.cost_synapse * static_cast<double>(genome.synapses.size());
}

std::vector<std::size_t> best_first(std::span<const Candidate> candidates) {
  std::vector<std::size_t> order(candidates.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const auto& x = candidates[a];
    const auto& y = candidates[b];
    if (x.system_fitness != y.system_fitness) return x.system_fitness > y.system_fitness;
    return x.id < y.id;
  });
  return order;
}

std::vector<double> birth_rates(std::span<const Candidate> candidates, const Ens3Params& params) {
  const std::size_t n = candidates.size();
  const double target = static_cast<double>(params.target_size);
  std::vector<double> rates(n, n == 0 ? 0.0 : target / static_cast<double>(n));
  if (n < 2) return rates;
  double mean = 0.0;
  double best = candidates[0].system_fitness;
  for (const auto& c : candidates) {
    mean += c.system_fitness;
    best = std::max(best, c.system_fitness);
  }
  mean /= static_cast<double>(n);
  double squares = 0.0;
  for (const auto& c : candidates) squares += (c.system_fitness - mean) * (c.system_fitness - mean);
  const double sigma = std::sqrt(squares / static_cast<double>(n - 1));
  if (!(sigma > 0.0) || !std::isfinite(sigma)) return rates;
  // Every exponent is <= 0 and the best's is 0, so the sum is >= 1: no overflow, no 0/0.
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    rates[i] = std::exp(-params.gamma * (best - candidates[i].system_fitness) / sigma);
    sum += rates[i];
  }
  for (double& r : rates) r = target * r / sum;
  return rates;
}

std::size_t next_generation_size(std::span<const std::size_t> counts) {
  std::size_t size = 0;
  for (std::size_t c : counts) size += c > 0 ? c + 1 : 0;
  return size;
}

void enforce_size_bounds(std::span<const Candidate> candidates, std::vector<std::size_t>& counts,
                         const Ens3Params& params) {
  if (candidates.empty()) return;
  const auto order = best_first(candidates);
  std::vector<std::size_t> floor(candidates.size(), 0);
  for (std::size_t r = 0; r < order.size() && r < params.keep_best; ++r) floor[order[r]] = 1;
  std::size_t size = next_generation_size(counts);
  for (auto worst = order.rbegin(); size > params.max_size && worst != order.rend();) {
    std::size_t& count = counts[*worst];
    if (count <= floor[*worst]) {
      ++worst;
      continue;
    }
    size -= count == 1 ? 2 : 1;
    --count;
  }
  while (size < params.min_size) {
    std::size_t& count = counts[order.front()];
    size += count == 0 ? 2 : 1;
    ++count;
  }
}

std::vector<std::size_t> select_offspring_counts(std::span<const Candidate> candidates, const Ens3Params& params,
                                                 std::uint64_t run_seed, std::uint64_t generation,
                                                 std::uint64_t population_index) {
  const auto rates = birth_rates(candidates, params);
  std::vector<std::size_t> counts(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    isee::Rng rng(isee::derive_seed(run_seed, {static_cast<std::uint64_t>(isee::Stream::Selection), generation,
                                               population_index, candidates[i].id}));
    counts[i] = static_cast<std::size_t>(rng.poisson(rates[i]));
  }
  const auto order = best_first(candidates);
  for (std::size_t r = 0; r < order.size() && r < params.keep_best; ++r)
    counts[order[r]] = std::max<std::size_t>(counts[order[r]], 1);
  enforce_size_bounds(candidates, counts, params);
  return counts;
}

}  // namespace evosun
