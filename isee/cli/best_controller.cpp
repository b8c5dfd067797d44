#include "isee/cli/best_controller.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/input_error.hpp"
#include "common/json_text.hpp"
#include "evosun/core/blueprint.hpp"
#include "hinton/eval/gait_settings.hpp"
#include "hinton/io/net_json.hpp"

namespace isee::cli {
namespace {

hinton::GaitSettings settings_of(const evosun::Experiment& e) {
  hinton::GaitSettings g;
  g.robot = e.robot;
  g.sensor_noise = e.evaluation.sim.sensor_noise;
  g.contact_sensors = e.evaluation.sim.contact_sensors;
  g.substeps = e.evaluation.sim.substeps;
  g.net_updates_per_tick = e.evaluation.net_updates_per_tick;
  return g;
}

// "fore_leg:12,hind_leg:3(partner),cpg:0(partner)" -> population -> id; the credit marks do not
// change the controller.
std::map<std::string, std::uint64_t> parse_members(const std::string& text) {
  std::map<std::string, std::uint64_t> out;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ',')) {
    const auto colon = item.rfind(':');
    if (colon == std::string::npos) throw InputError("run.db task members '" + text + "' are malformed");
    out[item.substr(0, colon)] = std::stoull(item.substr(colon + 1));
  }
  return out;
}

struct Group {
  std::map<std::string, std::uint64_t> members;
  double sum = 0;
  unsigned trials = 0;
  std::uint64_t first_task = 0;
  double mean() const { return sum / trials; }
};

}  // namespace

evosun::Blueprint blueprint_of(const evosun::Experiment& e) {
  if (!e.evolution.blueprint.instances.empty()) return e.evolution.blueprint;
  std::vector<std::string> names;
  for (const auto& p : e.evolution.populations) names.push_back(p.name);
  return evosun::one_instance_per_population(names);
}

evosun::Experiment recorded_experiment(const evosun::RunRecord& rec) {
  return evosun::parse_experiment(rec.experiment_yaml, rec.experiment_path + " (as recorded in the run)",
                                  std::filesystem::path(rec.experiment_path).parent_path(), false);
}

void write_controller(hinton::NetSpec net, const evosun::Experiment& e, const std::string& out) {
  hinton::write_gait_settings(settings_of(e), net);
  std::ofstream f(out);
  if (!(f << hinton::net_to_json(net))) throw InputError("cannot write '" + out + "'");
}

BestController best_controller(evosun::RunStore& store, std::optional<std::uint64_t> generation) {
  const auto rows = store.generations();
  if (rows.empty()) throw InputError("run " + store.record().run_id + " has no evaluated generation yet");
  const std::uint64_t gen = generation.value_or(rows.back().index);
  const auto tasks = store.tasks(gen);
  if (tasks.empty()) throw InputError("run " + store.record().run_id + " has no generation " + std::to_string(gen));
  const auto& rec = store.record();
  const auto experiment = recorded_experiment(rec);
  // The group with the best mean over its trials; ties go to the earliest task.
  std::map<std::map<std::string, std::uint64_t>, Group> groups;
  for (const auto& t : tasks) {
    auto members = parse_members(t.members);
    auto [it, fresh] = groups.try_emplace(members);
    if (fresh) {
      it->second.members = members;
      it->second.first_task = t.task_id;
    }
    it->second.sum += t.fitness;
    ++it->second.trials;
  }
  const Group* best = nullptr;
  for (const auto& [k, g] : groups)
    if (!best || g.mean() > best->mean() || (g.mean() == best->mean() && g.first_task < best->first_task)) best = &g;
  std::map<std::string, hinton::NetSpec> nets;
  evosun::GenomesByPopulation genomes;
  std::string members;
  for (const auto& [pop, id] : best->members) {
    auto net = store.network(pop, id);
    if (!net) throw InputError("run.db has no network " + pop + "/" + std::to_string(id));
    nets.emplace(pop, std::move(*net));
    members += (members.empty() ? "" : ",") + pop + ":" + std::to_string(id);
  }
  for (const auto& [pop, net] : nets) genomes.emplace(pop, &net);
  hinton::NetSpec controller = evosun::assemble(blueprint_of(experiment), genomes);
  controller.name = rec.run_id + "-g" + std::to_string(gen);
  controller.description = "Best controller of generation " + std::to_string(gen) + " of run " + rec.run_id +
                           " (experiment " + rec.experiment_path + ", seed " + std::to_string(rec.seed) + ")";
  controller.metadata["evolved.run_id"] = rec.run_id;
  controller.metadata["evolved.experiment"] = rec.experiment_path;
  controller.metadata["evolved.seed"] = std::to_string(rec.seed);
  controller.metadata["evolved.command"] = rec.command_line;
  controller.metadata["evolved.generation"] = std::to_string(gen);
  controller.metadata["evolved.members"] = members;
  controller.metadata["evolved.fitness"] = json_number(best->mean());
  controller.metadata["evolved.trials"] = std::to_string(best->trials);
  hinton::write_gait_settings(settings_of(experiment), controller);
  BestController out;
  out.generation = gen;
  out.controller = std::move(controller);
  out.genomes = std::move(nets);
  out.members = members;
  out.fitness = best->mean();
  out.trials = best->trials;
  return out;
}

}  // namespace isee::cli
