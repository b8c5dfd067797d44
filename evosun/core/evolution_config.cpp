// Checks of EvolutionConfig (a new run) and EvolutionState (a resumed run).
#include <set>

#include "evosun/core/evolution_state.hpp"

namespace evosun {

std::string_view seeding_name(TrialSeeding seeding) {
  switch (seeding) {
    case TrialSeeding::Shared: return "shared";
    case TrialSeeding::PerGroup: return "per_group";
  }
  return "?";
}

std::optional<TrialSeeding> parse_seeding(std::string_view name) {
  for (TrialSeeding s : {TrialSeeding::Shared, TrialSeeding::PerGroup})
    if (seeding_name(s) == name) return s;
  return std::nullopt;
}

namespace {

void add_prefixed(std::vector<std::string>& errors, const std::string& prefix, const std::vector<std::string>& more) {
  for (const auto& e : more) errors.push_back(prefix + e);
}

void check_run_settings(std::vector<std::string>& errors, PairingPolicy pairing, std::size_t trials,
                        TrialSeeding seeding) {
  if (pairing_name(pairing) == "?") errors.push_back("pairing: must be best, alternating or index");
  if (trials < 1) errors.push_back("trials = 0: must be >= 1");
  if (seeding_name(seeding) == "?") errors.push_back("seeding: must be shared or per_group");
}

}  // namespace

std::vector<std::string> config_errors(const EvolutionConfig& config) {
  std::vector<std::string> errors;
  if (config.populations.empty()) errors.push_back("no populations");
  std::set<std::string> names;
  std::vector<std::string> name_list;
  for (std::size_t p = 0; p < config.populations.size(); ++p) {
    const auto& pop = config.populations[p];
    const std::string prefix = "population #" + std::to_string(p) + " '" + pop.name + "': ";
    if (pop.name.empty())
      errors.push_back(prefix + "empty name");
    else if (!names.insert(pop.name).second)
      errors.push_back(prefix + "duplicate name");
    name_list.push_back(pop.name);
    add_prefixed(errors, prefix, validation_errors(pop.params));
    if (pop.start.empty()) errors.push_back(prefix + "no start network");
    if (pop.params.algorithm == Algorithm::Cmaes && pop.start.size() > 1)
      errors.push_back(prefix + "algorithm cmaes starts from one network, not " + std::to_string(pop.start.size()));
    for (std::size_t s = 0; s < pop.start.size(); ++s)
      add_prefixed(errors, prefix + "start network #" + std::to_string(s) + ": ",
                   start_genome_errors(pop.start[s], pop.params));
  }
  check_run_settings(errors, config.pairing, config.trials, config.seeding);
  const Blueprint blueprint =
      config.blueprint.instances.empty() ? one_instance_per_population(name_list) : config.blueprint;
  add_prefixed(errors, "blueprint: ", blueprint_errors(blueprint, name_list));
  if (!errors.empty()) return errors;
  // Variation never touches INPUT/OUTPUT neurons or names, so if every start network assembles
  // now, every descendant will.
  for (const auto& pop : config.populations) {
    for (std::size_t s = 0; s < pop.start.size(); ++s) {
      GenomesByPopulation genomes;
      for (const auto& other : config.populations)
        genomes.emplace(other.name, &(other.name == pop.name ? pop.start[s] : other.start.front()));
      try {
        assemble(blueprint, genomes);
      } catch (const AssemblyError& e) {
        errors.push_back("population '" + pop.name + "' start network #" + std::to_string(s) +
                         ": assembly failed: " + e.what());
      }
    }
  }
  return errors;
}

std::vector<std::string> state_errors(const EvolutionState& state) {
  std::vector<std::string> errors;
  if (state.populations.empty()) errors.push_back("state: no populations");
  if (state.partners.size() != state.populations.size())
    errors.push_back("state: " + std::to_string(state.partners.size()) + " partners for " +
                     std::to_string(state.populations.size()) + " populations");
  check_run_settings(errors, state.pairing, state.trials, state.seeding);
  std::vector<std::string> names;
  for (const auto& pop : state.populations) {
    const std::string prefix = "state: population '" + pop.name + "': ";
    names.push_back(pop.name);
    add_prefixed(errors, prefix, validation_errors(pop.params));
    if (pop.members.empty()) errors.push_back(prefix + "no members");
    if ((pop.params.algorithm == Algorithm::Cmaes) == pop.search_state.empty())
      errors.push_back(prefix + (pop.search_state.empty() ? "algorithm cmaes without its search state"
                                                          : "a search state, but the algorithm is not cmaes"));
    std::set<IndividualId> ids;
    for (const auto& m : pop.members) {
      if (!ids.insert(m.id).second) errors.push_back(prefix + "duplicate individual id " + std::to_string(m.id));
      if (m.id == 0 || m.id >= pop.next_id)
        errors.push_back(prefix + "individual id " + std::to_string(m.id) + " outside 1.." +
                         std::to_string(pop.next_id - 1));
      add_prefixed(errors, prefix + "individual " + std::to_string(m.id) + ": ", genome_errors(m.genome));
    }
  }
  add_prefixed(errors, "state: blueprint: ", blueprint_errors(state.blueprint, names));
  return errors;
}

}  // namespace evosun
