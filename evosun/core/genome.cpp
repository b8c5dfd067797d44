#include "evosun/core/genome.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace evosun {

using hinton::Role;

std::size_t count_hidden(const Genome& genome) {
  return static_cast<std::size_t>(std::count_if(genome.neurons.begin(), genome.neurons.end(),
                                                [](const auto& n) { return n.role == Role::Hidden; }));
}

bool is_port(const hinton::Neuron& neuron) { return !neuron.name.empty() && neuron.name.front() == '@'; }

std::uint32_t next_neuron_id(const Genome& genome) {
  std::uint32_t next = 0;
  for (const auto& n : genome.neurons) next = std::max(next, n.id + 1);
  return next;
}

void remove_neuron(Genome& genome, std::uint32_t id) {
  std::erase_if(genome.neurons, [id](const auto& n) { return n.id == id; });
  std::erase_if(genome.synapses, [id](const auto& s) { return s.source == id || s.target == id; });
}

void remove_isolated_hidden(Genome& genome) {
  std::unordered_set<std::uint32_t> connected;
  for (const auto& s : genome.synapses) {
    if (s.source == s.target) continue;
    connected.insert(s.source);
    connected.insert(s.target);
  }
  std::vector<std::uint32_t> isolated;
  for (const auto& n : genome.neurons)
    if (n.role == Role::Hidden && !is_port(n) && !connected.contains(n.id)) isolated.push_back(n.id);
  for (std::uint32_t id : isolated) remove_neuron(genome, id);
}

std::vector<std::string> genome_errors(const Genome& genome) {
  std::vector<std::string> errors;
  std::unordered_map<std::uint32_t, Role> role_of;
  for (std::size_t i = 0; i < genome.neurons.size(); ++i) {
    const auto& n = genome.neurons[i];
    const std::string where = "neuron #" + std::to_string(i) + " (id " + std::to_string(n.id) + ")";
    if (!role_of.emplace(n.id, n.role).second) errors.push_back(where + ": duplicate id");
    if (hinton::role_name(n.role) == "?") errors.push_back(where + ": invalid role");
    if (!std::isfinite(n.bias)) errors.push_back(where + ": bias is not finite");
    if (n.role == Role::Input && n.bias != 0.0) errors.push_back(where + ": INPUT neuron with bias != 0");
  }
  std::set<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::size_t i = 0; i < genome.synapses.size(); ++i) {
    const auto& s = genome.synapses[i];
    const std::string where =
        "synapse #" + std::to_string(i) + " (" + std::to_string(s.source) + " -> " + std::to_string(s.target) + ")";
    if (!role_of.contains(s.source)) errors.push_back(where + ": unknown source id");
    const auto target = role_of.find(s.target);
    if (target == role_of.end())
      errors.push_back(where + ": unknown target id");
    else if (target->second == Role::Input)
      errors.push_back(where + ": target is an INPUT neuron");
    if (!pairs.emplace(s.source, s.target).second) errors.push_back(where + ": duplicate synapse");
    if (!std::isfinite(s.weight)) errors.push_back(where + ": weight is not finite");
  }
  return errors;
}

double weight_limit(const hinton::Neuron& source, const Ens3Params& params) {
  if (source.role == hinton::Role::Input && is_port(source))
    return std::min(params.limit_weight, params.limit_port_weight);
  return params.limit_weight;
}

bool may_connect(const hinton::Neuron& source, const hinton::Neuron& target, PortWiring wiring) {
  if (wiring == PortWiring::Open || source.role != hinton::Role::Input || !is_port(source)) return true;
  return target.role == hinton::Role::Hidden && is_port(target);
}

std::vector<std::string> start_genome_errors(const Genome& genome, const Ens3Params& params) {
  auto errors = genome_errors(genome);
  const std::size_t hidden = count_hidden(genome);
  if (hidden > params.max_hidden)
    errors.push_back(std::to_string(hidden) +
                     " hidden neurons exceed max_hidden = " + std::to_string(params.max_hidden));
  if (genome.synapses.size() > params.max_synapses)
    errors.push_back(std::to_string(genome.synapses.size()) +
                     " synapses exceed max_synapses = " + std::to_string(params.max_synapses));
  for (const auto& n : genome.neurons)
    if (std::abs(n.bias) > params.limit_bias)
      errors.push_back("neuron id " + std::to_string(n.id) +
                       ": |bias| exceeds limit_bias = " + std::to_string(params.limit_bias));
  std::unordered_map<std::uint32_t, const hinton::Neuron*> by_id;
  for (const auto& n : genome.neurons) by_id.emplace(n.id, &n);
  for (const auto& s : genome.synapses) {
    const auto source = by_id.find(s.source);
    const bool from_port = source != by_id.end() && weight_limit(*source->second, params) < params.limit_weight;
    const double limit = from_port ? params.limit_port_weight : params.limit_weight;
    if (std::abs(s.weight) > limit)
      errors.push_back("synapse " + std::to_string(s.source) + " -> " + std::to_string(s.target) +
                       ": |weight| exceeds " + (from_port ? "limit_port_weight = " : "limit_weight = ") +
                       std::to_string(limit));
  }
  // The rule holds from the start, so every descendant keeps it (variation only adds what it allows).
  if (params.port_wiring != PortWiring::Open) {
    for (const auto& s : genome.synapses) {
      const auto source = by_id.find(s.source), target = by_id.find(s.target);
      if (source == by_id.end() || target == by_id.end()) continue;  // genome_errors names it
      if (!may_connect(*source->second, *target->second, params.port_wiring))
        errors.push_back("synapse " + std::to_string(s.source) + " (" + source->second->name + ") -> " +
                         std::to_string(s.target) +
                         ": port_wiring = " + std::string(port_wiring_name(params.port_wiring)) +
                         " lets an input port feed only the module's interneuron (a HIDDEN neuron named '@...')");
    }
  }
  return errors;
}

}  // namespace evosun
