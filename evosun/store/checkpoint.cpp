#include "evosun/store/checkpoint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "common/app.hpp"
#include "hinton/io/net_proto.hpp"
#include "proto/run.pb.h"

namespace evosun {
namespace {

namespace pb = isee::run::v1;

// Parameters added after the first checkpoints were written: a checkpoint without one resumes
// with its default. Any other missing parameter means a damaged checkpoint.
constexpr std::array<std::string_view, 4> kParamsAddedLater = {"fitness_memory", "cmaes_sigma", "cmaes_range",
                                                               "limit_port_weight"};

bool added_later(std::string_view key) {
  return std::find(kParamsAddedLater.begin(), kParamsAddedLater.end(), key) != kParamsAddedLater.end();
}

void encode(const Individual& in, pb::Individual& out) {
  out.set_id(in.id);
  *out.mutable_genome() = hinton::to_proto(in.genome);
  out.set_age(in.age);
  out.set_parent(in.parent);
  out.set_born(in.born);
  if (in.fitness) out.set_fitness(*in.fitness);
  if (in.system_fitness) out.set_system_fitness(*in.system_fitness);
  if (in.remembered_fitness) out.set_remembered_fitness(*in.remembered_fitness);
}

Individual decode(const pb::Individual& in, const std::string& where) {
  Individual out;
  out.id = in.id();
  out.genome = hinton::to_spec(in.genome(), where);
  out.age = in.age();
  out.parent = in.parent();
  out.born = in.born();
  if (in.has_fitness()) out.fitness = in.fitness();
  if (in.has_system_fitness()) out.system_fitness = in.system_fitness();
  if (in.has_remembered_fitness()) {
    if (!std::isfinite(in.remembered_fitness()))
      throw isee::InputError(where + ": individual " + std::to_string(in.id()) +
                             " has a non-finite remembered fitness");
    out.remembered_fitness = in.remembered_fitness();
  }
  return out;
}

}  // namespace

std::string encode_checkpoint(const EvolutionState& s) {
  pb::Checkpoint c;
  c.set_run_seed(s.run_seed);
  c.set_generation(s.generation);
  for (const auto& inst : s.blueprint.instances) {
    auto* i = c.add_blueprint();
    i->set_population(inst.population);
    i->set_name(inst.name);
    for (const auto& [k, v] : inst.substitutions) (*i->mutable_substitutions())[k] = v;
  }
  c.set_pairing(std::string(pairing_name(s.pairing)));
  c.set_trials(s.trials);
  c.set_seeding(std::string(seeding_name(s.seeding)));
  for (const auto& pop : s.populations) {
    auto* p = c.add_populations();
    p->set_name(pop.name);
    for_each_param(pop.params, [&](const char* key, const auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, Freeze>)
        p->set_freeze(std::string(freeze_name(field)));
      else if constexpr (std::is_same_v<T, PortWiring> || std::is_same_v<T, Algorithm>)
        (*p->mutable_params())[key] = static_cast<double>(static_cast<int>(field));
      else
        (*p->mutable_params())[key] = static_cast<double>(field);
    });
    for (const auto& m : pop.members) encode(m, *p->add_members());
    p->set_next_id(pop.next_id);
    p->set_search_state(pop.search_state);
  }
  for (const auto& ind : s.partners) encode(ind, *c.add_partners());
  c.set_first_task_id(s.first_task_id);
  for (const auto& r : s.results) {
    auto* t = c.add_results();
    t->set_present(r.has_value());
    if (r) t->set_fitness(*r);
  }
  return c.SerializeAsString();
}

EvolutionState decode_checkpoint(const std::string& bytes) {
  pb::Checkpoint c;
  if (!c.ParseFromString(bytes)) throw isee::InputError("checkpoint is not a parsable isee.run.v1.Checkpoint");
  EvolutionState s;
  s.run_seed = c.run_seed();
  s.generation = c.generation();
  for (const auto& i : c.blueprint()) {
    Instance inst{i.population(), i.name(), {}};
    for (const auto& [k, v] : i.substitutions()) inst.substitutions[k] = v;
    s.blueprint.instances.push_back(std::move(inst));
  }
  const auto pairing = parse_pairing(c.pairing());
  const auto seeding = parse_seeding(c.seeding());
  if (!pairing || !seeding) throw isee::InputError("checkpoint has an unknown pairing or seeding");
  s.pairing = *pairing;
  s.seeding = *seeding;
  s.trials = c.trials();
  for (const auto& p : c.populations()) {
    Population pop;
    pop.name = p.name();
    for_each_param(pop.params, [&](const char* key, auto& field) {
      using T = std::decay_t<decltype(field)>;
      if constexpr (std::is_same_v<T, Freeze>) {
        const auto f = parse_freeze(p.freeze());
        if (!f) throw isee::InputError("checkpoint population '" + p.name() + "': unknown freeze '" + p.freeze() + "'");
        field = *f;
      } else if constexpr (std::is_same_v<T, PortWiring>) {
        const auto it = p.params().find(key);
        if (it == p.params().end()) return;  // a checkpoint from before the rule: open wiring
        if (it->second != 0.0 && it->second != 1.0)
          throw isee::InputError("checkpoint population '" + p.name() + "': unknown port_wiring " +
                                 std::to_string(it->second));
        field = it->second == 0.0 ? PortWiring::Open : PortWiring::Interneuron;
      } else if constexpr (std::is_same_v<T, Algorithm>) {
        const auto it = p.params().find(key);
        if (it == p.params().end()) return;  // a checkpoint from before CMA-ES: ENS3
        if (it->second != 0.0 && it->second != 1.0)
          throw isee::InputError("checkpoint population '" + p.name() + "': unknown algorithm " +
                                 std::to_string(it->second));
        field = it->second == 0.0 ? Algorithm::Ens3 : Algorithm::Cmaes;
      } else {
        const auto it = p.params().find(key);
        if (it == p.params().end() && added_later(key)) return;  // keeps its default
        if (it == p.params().end())
          throw isee::InputError("checkpoint population '" + p.name() + "' lacks parameter " + key);
        field = static_cast<T>(it->second);
      }
    });
    for (const auto& m : p.members()) pop.members.push_back(decode(m, "checkpoint population '" + p.name() + "'"));
    pop.next_id = p.next_id();
    pop.search_state = p.search_state();
    s.populations.push_back(std::move(pop));
  }
  for (const auto& ind : c.partners()) s.partners.push_back(decode(ind, "checkpoint partner"));
  s.first_task_id = c.first_task_id();
  for (const auto& r : c.results())
    s.results.push_back(r.present() ? std::optional<double>(r.fitness()) : std::nullopt);
  return s;
}

}  // namespace evosun
