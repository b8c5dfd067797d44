// Variation operators 3-6: insertion and deletion of synapses and hidden neurons (ISEE EvoObject).
#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "evosun/core/variation.hpp"

namespace evosun {

using hinton::Role;

namespace {

// A new synapse's weight, within the bound of its source (weight_limit).
double new_weight(const hinton::Neuron& source, const Ens3Params& params, isee::Rng& rng) {
  const double limit = weight_limit(source, params);
  return std::clamp(rng.normal(0.0, params.sigma_weight), -limit, limit);
}

}  // namespace

void insert_synapses(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  const std::size_t n = genome.neurons.size();
  std::unordered_map<std::uint32_t, std::size_t> index_of;
  for (std::size_t i = 0; i < n; ++i) index_of.emplace(genome.neurons[i].id, i);
  // present[source * n + target]: the pairs that had a synapse before this operator.
  std::vector<bool> present(n * n, false);
  for (const auto& s : genome.synapses) present[index_of.at(s.source) * n + index_of.at(s.target)] = true;

  for (std::size_t source = 0; source < n; ++source) {
    for (std::size_t target = 0; target < n; ++target) {
      if (genome.synapses.size() >= params.max_synapses) return;
      if (genome.neurons[target].role == Role::Input || present[source * n + target]) continue;
      if (!may_connect(genome.neurons[source], genome.neurons[target], params.port_wiring)) continue;
      if (!rng.chance(params.p_insert_synapse)) continue;
      genome.synapses.push_back(
          {genome.neurons[source].id, genome.neurons[target].id, new_weight(genome.neurons[source], params, rng)});
    }
  }
}

namespace {

// One trial of insert_neurons once the coin said yes. Returns whether the neuron was kept.
bool add_connected_neuron(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  const std::uint32_t id = next_neuron_id(genome);
  const std::size_t n_before = genome.neurons.size();
  genome.neurons.push_back({.id = id, .role = Role::Hidden, .bias = 0.0, .name = {}, .module = {}});
  const auto room = [&] { return genome.synapses.size() < params.max_synapses; };
  bool has_input = false;
  bool has_output = false;
  for (std::size_t i = 0; i < n_before && room(); ++i) {
    // The new neuron is no port, so a port may not feed it under PortWiring::Interneuron.
    if (!may_connect(genome.neurons[i], genome.neurons[n_before], params.port_wiring)) continue;
    if (!rng.chance(params.connectivity)) continue;
    genome.synapses.push_back({genome.neurons[i].id, id, new_weight(genome.neurons[i], params, rng)});
    has_input = true;
  }
  if (room() && rng.chance(params.connectivity))
    genome.synapses.push_back({id, id, new_weight(genome.neurons[n_before], params, rng)});
  for (std::size_t i = 0; i < n_before && room(); ++i) {
    if (genome.neurons[i].role == Role::Input) continue;
    if (!rng.chance(params.connectivity)) continue;
    genome.synapses.push_back({id, genome.neurons[i].id, new_weight(genome.neurons[n_before], params, rng)});
    has_output = true;
  }
  if (has_input && has_output) return true;
  remove_neuron(genome, id);
  return false;
}

}  // namespace

void insert_neurons(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  const std::size_t trials = genome.neurons.size();
  std::size_t hidden = count_hidden(genome);
  for (std::size_t t = 0; t < trials && hidden < params.max_hidden; ++t) {
    if (!rng.chance(params.p_insert_neuron)) continue;
    if (add_connected_neuron(genome, params, rng)) ++hidden;
  }
}

void delete_synapses(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  // An explicit loop: one draw per synapse in order (remove_if does not promise an order).
  std::vector<hinton::Synapse> kept;
  kept.reserve(genome.synapses.size());
  for (const auto& s : genome.synapses)
    if (!rng.chance(params.p_delete_synapse)) kept.push_back(s);
  genome.synapses = std::move(kept);
  remove_isolated_hidden(genome);
}

void delete_neurons(Genome& genome, const Ens3Params& params, isee::Rng& rng) {
  std::vector<std::uint32_t> doomed;
  for (const auto& n : genome.neurons)
    if (n.role == Role::Hidden && !is_port(n) && rng.chance(params.p_delete_neuron)) doomed.push_back(n.id);
  for (std::uint32_t id : doomed) remove_neuron(genome, id);
}

}  // namespace evosun
