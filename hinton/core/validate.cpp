#include "hinton/core/validate.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>
#include <utility>

namespace hinton {
namespace {

std::string format_number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

std::string describe_synapse(const Synapse& s, std::size_t position) {
  return "synapse #" + std::to_string(position) + " (" + std::to_string(s.source) + " -> " + std::to_string(s.target) +
         ")";
}

bool is_known_role(Role role) { return role == Role::Input || role == Role::Hidden || role == Role::Output; }

void check_neurons(const NetSpec& spec, std::unordered_map<std::uint32_t, std::size_t>& first_by_id,
                   std::vector<std::string>& errors) {
  // Channel names must be unique per role: (role, name) -> first position.
  std::map<std::pair<Role, std::string>, std::size_t> first_by_channel;
  for (std::size_t i = 0; i < spec.neurons.size(); ++i) {
    const Neuron& n = spec.neurons[i];
    const std::string what = describe_neuron(spec, i);
    const auto [it, inserted] = first_by_id.emplace(n.id, i);
    if (!inserted) {
      errors.push_back(what + ": duplicate id " + std::to_string(n.id) + " (first used by neuron #" +
                       std::to_string(it->second) + ")");
    }
    if (!is_known_role(n.role)) {
      errors.push_back(what + ": role is not INPUT, HIDDEN or OUTPUT (value " +
                       std::to_string(static_cast<int>(n.role)) + ")");
      continue;
    }
    if (!std::isfinite(n.bias)) {
      errors.push_back(what + ": bias is not finite (" + format_number(n.bias) + ")");
    } else if (n.role == Role::Input && n.bias != 0.0) {
      errors.push_back(what + ": an INPUT neuron is a buffer and must have bias 0 (got " + format_number(n.bias) + ")");
    }
    if (n.role == Role::Hidden) continue;
    if (n.name.empty()) {
      errors.push_back(what + ": missing name; every " + std::string(role_name(n.role)) +
                       " neuron needs the name of the channel it binds to");
      continue;
    }
    const auto [ch, fresh] = first_by_channel.emplace(std::make_pair(n.role, n.name), i);
    if (!fresh) {
      errors.push_back(what + ": duplicate " + std::string(role_name(n.role)) + " channel name '" + n.name +
                       "' (also " + describe_neuron(spec, ch->second) + ")");
    }
  }
}

void check_synapses(const NetSpec& spec, const std::unordered_map<std::uint32_t, std::size_t>& first_by_id,
                    std::vector<std::string>& errors) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> first_by_pair;
  for (std::size_t k = 0; k < spec.synapses.size(); ++k) {
    const Synapse& s = spec.synapses[k];
    const std::string what = describe_synapse(s, k);
    if (!first_by_id.contains(s.source)) {
      errors.push_back(what + ": source " + std::to_string(s.source) + " is not a neuron id");
    }
    const auto target = first_by_id.find(s.target);
    if (target == first_by_id.end()) {
      errors.push_back(what + ": target " + std::to_string(s.target) + " is not a neuron id");
    } else if (spec.neurons[target->second].role == Role::Input) {
      errors.push_back(what + ": target " + std::to_string(s.target) +
                       " is an INPUT neuron (inputs are buffers without incoming synapses)");
    }
    const auto [it, inserted] = first_by_pair.emplace(std::make_pair(s.source, s.target), k);
    if (!inserted) {
      errors.push_back(what + ": duplicate of synapse #" + std::to_string(it->second) +
                       " (at most one synapse per source and target)");
    }
    if (!std::isfinite(s.weight)) {
      errors.push_back(what + ": weight is not finite (" + format_number(s.weight) + ")");
    }
  }
}

}  // namespace

std::string describe_neuron(const NetSpec& spec, std::size_t position) {
  const Neuron& n = spec.neurons.at(position);
  std::string text =
      "neuron #" + std::to_string(position) + " (id " + std::to_string(n.id) + ", " + std::string(role_name(n.role));
  if (!n.name.empty()) text += " '" + n.name + "'";
  return text + ")";
}

std::vector<std::string> validation_errors(const NetSpec& spec) {
  std::vector<std::string> errors;
  std::unordered_map<std::uint32_t, std::size_t> first_by_id;
  check_neurons(spec, first_by_id, errors);
  check_synapses(spec, first_by_id, errors);
  return errors;
}

}  // namespace hinton
