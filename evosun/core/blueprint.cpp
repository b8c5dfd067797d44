#include "evosun/core/blueprint.hpp"

#include <algorithm>
#include <cstdint>
#include <set>
#include <unordered_map>

namespace evosun {

using hinton::Role;

Blueprint one_instance_per_population(const std::vector<std::string>& population_names) {
  Blueprint blueprint;
  for (const auto& name : population_names) blueprint.instances.push_back({name, name, {}});
  return blueprint;
}

namespace {

bool valid_key(std::string_view key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
  });
}

bool is_port_name(std::string_view name) { return !name.empty() && name.front() == '@'; }

}  // namespace

std::vector<std::string> blueprint_errors(const Blueprint& blueprint,
                                          const std::vector<std::string>& population_names) {
  std::vector<std::string> errors;
  if (blueprint.instances.empty()) errors.push_back("blueprint has no instances");
  std::set<std::string> names;
  std::set<std::string> used;
  for (std::size_t i = 0; i < blueprint.instances.size(); ++i) {
    const auto& inst = blueprint.instances[i];
    const std::string where = "instance #" + std::to_string(i) + " '" + inst.name + "'";
    if (inst.name.empty())
      errors.push_back(where + ": empty instance name");
    else if (!names.insert(inst.name).second)
      errors.push_back(where + ": duplicate instance name");
    if (std::find(population_names.begin(), population_names.end(), inst.population) == population_names.end())
      errors.push_back(where + ": unknown population '" + inst.population + "'");
    used.insert(inst.population);
    for (const auto& [key, value] : inst.substitutions)
      if (!valid_key(key)) errors.push_back(where + ": substitution key '" + key + "' must be non-empty [A-Za-z0-9_]");
  }
  for (const auto& p : population_names)
    if (!used.contains(p)) errors.push_back("population '" + p + "' has no instance in the blueprint");
  return errors;
}

std::string substitute(std::string_view text, const std::map<std::string, std::string>& substitutions) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    if (text[i] != '$') {
      out += text[i++];
      continue;
    }
    const std::string_view rest = text.substr(i + 1);
    if (!rest.empty() && rest.front() == '$') {
      out += '$';
      i += 2;
      continue;
    }
    if (!rest.empty() && rest.front() == '{') {
      const auto close = rest.find('}');
      if (close == std::string_view::npos)
        throw AssemblyError("name '" + std::string(text) + "': '${' without closing '}'");
      const std::string key(rest.substr(1, close - 1));
      const auto it = substitutions.find(key);
      if (it == substitutions.end())
        throw AssemblyError("name '" + std::string(text) + "': no substitution for '${" + key + "}'");
      out += it->second;
      i += 1 + close + 1;
      continue;
    }
    // Longest key matching here, so keys "leg" and "leg1" can coexist.
    const std::pair<const std::string, std::string>* match = nullptr;
    for (const auto& entry : substitutions)
      if (rest.starts_with(entry.first) && (!match || entry.first.size() > match->first.size())) match = &entry;
    if (!match)
      throw AssemblyError("name '" + std::string(text) + "': no substitution matches at '$" + std::string(rest) + "'");
    out += match->second;
    i += 1 + match->first.size();
  }
  return out;
}

namespace {

struct Placed {
  std::size_t instance = 0;
  std::uint32_t local_id = 0;
  Role role = Role::Hidden;
  std::string name;  // after substitution
};

}  // namespace

Genome assemble(const Blueprint& blueprint, const GenomesByPopulation& genomes) {
  const auto& instances = blueprint.instances;
  std::vector<const Genome*> genome_of(instances.size());
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const auto it = genomes.find(instances[k].population);
    if (it == genomes.end() || !it->second)
      throw AssemblyError("instance '" + instances[k].name + "': no genome for population '" + instances[k].population +
                          "'");
    genome_of[k] = it->second;
  }
  // Pass 1: substituted names, assembled ids for everything but input ports, port sources.
  Genome out;
  std::vector<std::unordered_map<std::uint32_t, std::uint32_t>> id_map(instances.size());
  std::vector<std::vector<Placed>> aliases(instances.size());
  std::map<std::string, std::pair<std::size_t, std::uint32_t>> port_source;  // name -> (instance, id)
  std::map<std::string, std::string> input_owner, output_owner;              // channel -> instance
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const auto& inst = instances[k];
    for (const auto& n : genome_of[k]->neurons) {
      std::string name;
      try {
        name = substitute(n.name, inst.substitutions);
      } catch (const AssemblyError& e) {
        throw AssemblyError("instance '" + inst.name + "': " + e.what());
      }
      if (is_port_name(name) != is_port_name(n.name))
        throw AssemblyError("instance '" + inst.name + "': neuron " + std::to_string(n.id) + " '" + n.name +
                            "': a substitution must not turn a name into a port or a port into a name");
      if (n.role == Role::Input && is_port_name(name)) {
        aliases[k].push_back({k, n.id, n.role, name});
        continue;
      }
      const auto id = static_cast<std::uint32_t>(out.neurons.size());
      id_map[k][n.id] = id;
      if (is_port_name(name)) {
        const auto [it, fresh] = port_source.emplace(name, std::pair{k, id});
        if (!fresh)
          throw AssemblyError("port '" + name + "' has two sources: instance '" + instances[it->second.first].name +
                              "' and instance '" + inst.name + "'");
      } else if (n.role != Role::Hidden) {
        auto& owner = n.role == Role::Input ? input_owner : output_owner;
        const std::string role(hinton::role_name(n.role));
        if (name.empty())
          throw AssemblyError("instance '" + inst.name + "': " + role + " neuron " + std::to_string(n.id) +
                              " has no channel name");
        const auto [it, fresh] = owner.emplace(name, inst.name);
        if (!fresh)
          throw AssemblyError("duplicate " + role + " channel '" + name + "' in instances '" + it->second + "' and '" +
                              inst.name + "'");
      }
      out.neurons.push_back({.id = id, .role = n.role, .bias = n.bias, .name = name, .module = inst.name});
    }
  }
  // Pass 2: resolve the aliases to their sources.
  for (std::size_t k = 0; k < instances.size(); ++k) {
    std::set<std::string> seen;
    for (const auto& alias : aliases[k]) {
      const std::string& inst = instances[k].name;
      if (!seen.insert(alias.name).second)
        throw AssemblyError("instance '" + inst + "': input port '" + alias.name + "' appears twice");
      const auto it = port_source.find(alias.name);
      if (it == port_source.end())
        throw AssemblyError("instance '" + inst + "': unresolved port '" + alias.name +
                            "' (no HIDDEN or OUTPUT neuron of another instance has this name)");
      if (it->second.first == k)
        throw AssemblyError("instance '" + inst + "': port '" + alias.name +
                            "' is aliased to a neuron of its own instance");
      id_map[k][alias.local_id] = it->second.second;
    }
  }
  // Pass 3: synapses, instance by instance in genome order.
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const auto& ids = id_map[k];
    for (const auto& s : genome_of[k]->synapses) {
      const auto source = ids.find(s.source);
      const auto target = ids.find(s.target);
      if (source == ids.end() || target == ids.end())
        throw AssemblyError("instance '" + instances[k].name + "': synapse " + std::to_string(s.source) + " -> " +
                            std::to_string(s.target) + " has an unknown endpoint");
      if (std::any_of(aliases[k].begin(), aliases[k].end(), [&](const Placed& a) { return a.local_id == s.target; }))
        throw AssemblyError("instance '" + instances[k].name + "': synapse into input port " +
                            std::to_string(s.target));
      out.synapses.push_back({source->second, target->second, s.weight});
    }
  }
  return out;
}

}  // namespace evosun
