#pragma once
// Random recurrent networks for tests and bench_net_step: n_input buffers, n_hidden + n_output tanh
// neurons, n_synapse distinct synapses (self-loops and cycles included) with N(0, 1) weights and
// N(0, 0.5) biases (weight_sigma scales the weights: 1 gives chaotic dynamics for dense nets, well
// below 1/sqrt(fan-in) contracting ones). Ids are shuffled so the dense layout differs from the
// spec order.
#include <algorithm>
#include <cstdint>
#include <set>
#include <string>
#include <utility>

#include "common/rng.hpp"
#include "hinton/core/net_spec.hpp"

namespace hinton::testing {

inline NetSpec random_net(std::uint64_t seed, std::size_t n_input, std::size_t n_hidden, std::size_t n_output,
                          std::size_t n_synapse, double weight_sigma = 1.0) {
  isee::Rng rng(isee::derive_seed(seed, {n_input, n_hidden, n_output, n_synapse}));
  const std::size_t n = n_input + n_hidden + n_output;
  std::vector<std::uint32_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::uint32_t>(3 * i + 1);
  for (std::size_t i = n; i > 1; --i) std::swap(ids[i - 1], ids[rng.below(i)]);  // Fisher-Yates

  NetSpec spec;
  for (std::size_t i = 0; i < n; ++i) {
    Neuron neuron;
    neuron.id = ids[i];
    neuron.role = i < n_input ? Role::Input : i < n_input + n_hidden ? Role::Hidden : Role::Output;
    neuron.bias = neuron.role == Role::Input ? 0.0 : rng.normal(0.0, 0.5);
    if (neuron.role != Role::Hidden) neuron.name = "ch" + std::to_string(i);
    spec.neurons.push_back(neuron);
  }
  const std::size_t possible = n * (n - n_input);
  n_synapse = std::min(n_synapse, possible);
  std::set<std::pair<std::size_t, std::size_t>> used;
  while (used.size() < n_synapse) {
    const std::size_t source = rng.below(n);
    const std::size_t target = n_input + rng.below(n - n_input);
    if (!used.emplace(source, target).second) continue;
    spec.synapses.push_back(Synapse{ids[source], ids[target], rng.normal(0.0, weight_sigma)});
  }
  return spec;
}

}  // namespace hinton::testing
