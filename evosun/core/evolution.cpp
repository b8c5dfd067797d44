#include "evosun/core/evolution.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/rng.hpp"
#include "evosun/core/cmaes_population.hpp"
#include "evosun/core/reproduction.hpp"
#include "evosun/core/selection.hpp"

namespace evosun {

namespace {

std::string joined(const std::vector<std::string>& errors) {
  std::string text;
  for (const auto& e : errors) text += (text.empty() ? "" : "\n") + e;
  return text;
}

}  // namespace

Evolution::Evolution(const EvolutionConfig& config, std::uint64_t run_seed) {
  if (const auto errors = config_errors(config); !errors.empty()) throw ConfigError(joined(errors));
  state_.run_seed = run_seed;
  std::vector<std::string> names;
  for (const auto& p : config.populations) names.push_back(p.name);
  state_.blueprint = config.blueprint.instances.empty() ? one_instance_per_population(names) : config.blueprint;
  state_.pairing = config.pairing;
  state_.trials = config.trials;
  state_.seeding = config.seeding;
  for (std::size_t p = 0; p < config.populations.size(); ++p) {
    const auto& setup = config.populations[p];
    state_.populations.push_back(setup.params.algorithm == Algorithm::Cmaes
                                     ? make_cmaes_population(setup.name, setup.params, setup.start.front(), run_seed, p)
                                     : make_start_population(setup.name, setup.params, setup.start, run_seed, p));
    state_.partners.push_back(state_.populations.back().members.front());
  }
  regroup();
  state_.results.assign(groups_.size() * state_.trials, std::nullopt);
}

Evolution::Evolution(EvolutionState state) : state_(std::move(state)) {
  if (const auto errors = state_errors(state_); !errors.empty()) throw ConfigError(joined(errors));
  regroup();
  if (state_.results.size() != groups_.size() * state_.trials)
    throw ConfigError("state has " + std::to_string(state_.results.size()) + " result slots, but its " +
                      std::to_string(groups_.size()) + " groups x " + std::to_string(state_.trials) + " trials need " +
                      std::to_string(groups_.size() * state_.trials));
}

void Evolution::regroup() {
  std::vector<IndividualId> partner_ids;
  for (const auto& partner : state_.partners) partner_ids.push_back(partner.id);
  groups_ = make_groups(state_.pairing, state_.populations, partner_ids);
}

std::optional<std::size_t> Evolution::alternating_partner_turn() const {
  if (state_.pairing != PairingPolicy::Alternating) return std::nullopt;
  std::vector<std::size_t> evolving;
  for (std::size_t p = 0; p < state_.populations.size(); ++p)
    if (state_.populations[p].params.freeze != Freeze::Full) evolving.push_back(p);
  if (evolving.empty()) return std::nullopt;
  return evolving[state_.generation % evolving.size()];
}

std::size_t Evolution::population_index(std::string_view name) const {
  for (std::size_t p = 0; p < state_.populations.size(); ++p)
    if (state_.populations[p].name == name) return p;
  throw std::out_of_range("unknown population '" + std::string(name) + "'");
}

EvalTask Evolution::task(TaskId id) const {
  if (id < state_.first_task_id || id - state_.first_task_id >= task_count())
    throw std::out_of_range("task " + std::to_string(id) + " is not a task of generation " +
                            std::to_string(state_.generation));
  const std::size_t k = id - state_.first_task_id;
  const std::size_t g = k / state_.trials;
  EvalTask t;
  t.id = id;
  t.generation = state_.generation;
  t.members = groups_[g];
  t.trial = static_cast<std::uint32_t>(k % state_.trials);
  const auto tag = static_cast<std::uint64_t>(isee::Stream::TrialSeed);
  t.seed = state_.seeding == TrialSeeding::Shared
               ? isee::derive_seed(state_.run_seed, {tag, state_.generation, t.trial})
               : isee::derive_seed(state_.run_seed, {tag, state_.generation, t.trial, g + 1});
  GenomesByPopulation genomes;
  std::string members;
  for (const auto& m : t.members) {
    const Population& pop = state_.populations[m.population];
    const Genome* genome = nullptr;
    for (const auto& ind : pop.members)
      if (ind.id == m.id) genome = &ind.genome;
    if (!genome && state_.partners[m.population].id == m.id) genome = &state_.partners[m.population].genome;
    if (!genome)
      throw std::logic_error("task: individual " + std::to_string(m.id) + " of '" + pop.name + "' not found");
    genomes.emplace(pop.name, genome);
    members += (members.empty() ? "" : " ") + pop.name + ":" + std::to_string(m.id);
  }
  t.network = assemble(state_.blueprint, genomes);
  t.network.name = "generation " + std::to_string(t.generation) + " task " + std::to_string(id);
  t.network.metadata = {
      {"generation", std::to_string(t.generation)}, {"members", members}, {"trial", std::to_string(t.trial)}};
  return t;
}

std::vector<EvalTask> Evolution::tasks() const {
  std::vector<EvalTask> all;
  all.reserve(task_count());
  for (std::size_t k = 0; k < task_count(); ++k) all.push_back(task(state_.first_task_id + k));
  return all;
}

bool Evolution::submit(const EvalResult& result) {
  if (result.task < state_.first_task_id || result.task - state_.first_task_id >= task_count())
    throw std::out_of_range("result for unknown task " + std::to_string(result.task) + " (generation " +
                            std::to_string(state_.generation) + " has tasks " + std::to_string(state_.first_task_id) +
                            ".." + std::to_string(state_.first_task_id + task_count() - 1) + ")");
  if (!std::isfinite(result.fitness))
    throw std::invalid_argument("result for task " + std::to_string(result.task) + ": fitness is not finite");
  auto& slot = state_.results[result.task - state_.first_task_id];
  if (slot) return false;
  slot = result.fitness;
  return true;
}

bool Evolution::generation_complete() const {
  for (const auto& r : state_.results)
    if (!r) return false;
  return true;
}

std::vector<TaskId> Evolution::missing_tasks() const {
  std::vector<TaskId> missing;
  for (std::size_t k = 0; k < state_.results.size(); ++k)
    if (!state_.results[k]) missing.push_back(state_.first_task_id + k);
  return missing;
}

GenerationStats Evolution::advance() {
  if (const auto missing = missing_tasks(); !missing.empty())
    throw std::logic_error("advance: " + std::to_string(missing.size()) + " of " + std::to_string(task_count()) +
                           " results missing, first task " + std::to_string(missing.front()));
  const std::size_t n_pop = state_.populations.size();
  // Credited fitness, summed in task order so arrival order cannot change the rounding.
  std::vector<std::vector<double>> sum(n_pop);
  std::vector<std::vector<std::size_t>> count(n_pop);
  std::vector<std::map<IndividualId, std::size_t>> index_of(n_pop);
  for (std::size_t p = 0; p < n_pop; ++p) {
    const auto& members = state_.populations[p].members;
    sum[p].assign(members.size(), 0.0);
    count[p].assign(members.size(), 0);
    for (std::size_t i = 0; i < members.size(); ++i) index_of[p][members[i].id] = i;
  }
  for (std::size_t k = 0; k < task_count(); ++k) {
    for (const auto& m : groups_[k / state_.trials]) {
      if (!m.credited) continue;
      const std::size_t i = index_of[m.population].at(m.id);
      sum[m.population][i] += *state_.results[k];
      ++count[m.population][i];
    }
  }
  GenerationStats stats;
  stats.generation = state_.generation;
  const std::optional<std::size_t> partner_turn = alternating_partner_turn();
  std::vector<Population> next(n_pop);
  for (std::size_t p = 0; p < n_pop; ++p) {
    Population evaluated = state_.populations[p];
    const Ens3Params& params = evaluated.params;
    std::vector<Candidate> candidates;
    PopulationStats ps;
    ps.name = evaluated.name;
    ps.size = evaluated.members.size();
    for (std::size_t i = 0; i < evaluated.members.size(); ++i) {
      Individual& ind = evaluated.members[i];
      if (count[p][i] == 0) throw std::logic_error("advance: individual without a credited task");
      ind.fitness = sum[p][i] / static_cast<double>(count[p][i]);
      double ranked = *ind.fitness;
      if (params.fitness_memory > 0.0) {
        if (ind.remembered_fitness)
          ranked = params.fitness_memory * *ind.remembered_fitness + (1.0 - params.fitness_memory) * ranked;
        ind.remembered_fitness = ranked;
      }
      ind.system_fitness = system_fitness(ranked, ind.genome, params);
      candidates.push_back({ind.id, *ind.system_fitness});
      ps.mean_fitness += *ind.fitness;
      ps.mean_system_fitness += *ind.system_fitness;
    }
    ps.mean_fitness /= static_cast<double>(ps.size);
    ps.mean_system_fitness /= static_cast<double>(ps.size);
    ps.best = evaluated.members[best_first(candidates).front()];
    ps.best_hidden = count_hidden(ps.best.genome);
    ps.best_synapses = ps.best.genome.synapses.size();
    if (params.algorithm == Algorithm::Cmaes) {
      // CMA-ES ranks by the same system fitness ENS3 would (remembered fitness and costs).
      std::vector<double> scores;
      for (const auto& m : evaluated.members) scores.push_back(*m.system_fitness);
      next[p] = next_cmaes_population(evaluated, scores, state_.generation + 1);
    } else if (params.freeze == Freeze::Full) {
      next[p] = evaluated;
      for (auto& m : next[p].members) {
        m.age += 1;
        m.fitness.reset();
        m.system_fitness.reset();
      }
    } else {
      const auto counts = select_offspring_counts(candidates, params, state_.run_seed, state_.generation, p);
      next[p] = reproduce(evaluated, counts, state_.run_seed, state_.generation + 1, p);
    }
    ps.next_size = next[p].members.size();
    if (!partner_turn || *partner_turn == p) state_.partners[p] = ps.best;
    stats.populations.push_back(std::move(ps));
    stats.evaluated.push_back(std::move(evaluated));
  }
  state_.populations = std::move(next);
  state_.first_task_id += task_count();
  state_.generation += 1;
  regroup();
  state_.results.assign(groups_.size() * state_.trials, std::nullopt);
  return stats;
}

void Evolution::set_params(std::string_view population, const Ens3Params& params) {
  const std::size_t p = population_index(population);
  if (const auto errors = validation_errors(params); !errors.empty())
    throw ConfigError("population '" + std::string(population) + "': " + joined(errors));
  if (params.algorithm != state_.populations[p].params.algorithm)
    throw ConfigError("population '" + std::string(population) + "': the algorithm cannot change during a run (" +
                      std::string(algorithm_name(state_.populations[p].params.algorithm)) + " -> " +
                      std::string(algorithm_name(params.algorithm)) + ")");
  if (params.algorithm == Algorithm::Cmaes && params.target_size != state_.populations[p].params.target_size)
    throw ConfigError("population '" + std::string(population) +
                      "': a CMA-ES population keeps its target_size during a run");
  state_.populations[p].params = params;
}

}  // namespace evosun
