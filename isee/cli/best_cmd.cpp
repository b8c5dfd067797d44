// `isee best DIR --out FILE [--generation G] [--genomes DIR]`: the best controller of a run, assembled from its
// populations' networks as evaluated, with the settings it was evolved under and its provenance
// in the metadata, so `isee speed --net FILE` runs it as bred.
// `isee assemble EXPERIMENT --out FILE`: the start controller of an experiment (the first start
// network of every population), to try start networks before evolving them.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/json_text.hpp"
#include "common/paths.hpp"
#include "evosun/config/experiment.hpp"
#include "evosun/core/blueprint.hpp"
#include "evosun/store/run_store.hpp"
#include "hinton/eval/gait_settings.hpp"
#include "hinton/io/net_json.hpp"
#include "isee/cli/commands.hpp"

namespace isee::cli {
namespace {

evosun::Blueprint blueprint_of(const evosun::Experiment& e) {
  if (!e.evolution.blueprint.instances.empty()) return e.evolution.blueprint;
  std::vector<std::string> names;
  for (const auto& p : e.evolution.populations) names.push_back(p.name);
  return evosun::one_instance_per_population(names);
}

hinton::GaitSettings settings_of(const evosun::Experiment& e) {
  hinton::GaitSettings g;
  g.robot = e.robot;
  g.sensor_noise = e.evaluation.sim.sensor_noise;
  g.contact_sensors = e.evaluation.sim.contact_sensors;
  g.substeps = e.evaluation.sim.substeps;
  g.net_updates_per_tick = e.evaluation.net_updates_per_tick;
  return g;
}

void write_net(hinton::NetSpec net, const evosun::Experiment& e, const std::string& out) {
  hinton::write_gait_settings(settings_of(e), net);
  std::ofstream f(out);
  if (!(f << hinton::net_to_json(net))) throw InputError("cannot write '" + out + "'");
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

void add_best_command(Program& program) {
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto generation = std::make_shared<std::optional<std::uint64_t>>();
  auto genomes_dir = std::make_shared<std::string>();
  auto* cmd = program.add_command("best", "Write the best controller of a run as a network file", [=] {
    auto store = evosun::RunStore::open(*dir);
    const auto rows = store.generations();
    if (rows.empty()) throw InputError("the run in '" + *dir + "' has no evaluated generation yet");
    const std::uint64_t gen = generation->value_or(rows.back().index);
    const auto tasks = store.tasks(gen);
    if (tasks.empty()) throw InputError("the run in '" + *dir + "' has no generation " + std::to_string(gen));
    const auto& rec = store.record();
    const auto experiment = evosun::parse_experiment(rec.experiment_yaml, rec.experiment_path + " (as recorded in the run)",
                                                     std::filesystem::path(rec.experiment_path).parent_path(), false);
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
    write_net(controller, experiment, *out);
    if (!genomes_dir->empty()) {
      // Each population's member on its own, as a start network for a later experiment
      // (thesis 3.3.4 fixes the legs of an evolved controller and evolves the coupling anew).
      std::filesystem::create_directories(*genomes_dir);
      for (auto& [pop, net] : nets) {
        hinton::NetSpec g = net;
        g.name = pop;
        g.description = "Population " + pop + " of the best controller of generation " + std::to_string(gen) +
                        " of run " + rec.run_id;
        for (const auto& [k, v] : controller.metadata)
          if (k.rfind("evolved.", 0) == 0) g.metadata[k] = v;
        const auto path = std::filesystem::path(*genomes_dir) / (pop + ".json");
        std::ofstream f(path);
        if (!(f << hinton::net_to_json(g))) throw InputError("cannot write '" + path.string() + "'");
      }
    }
    std::printf("generation %llu: %s fitness %.6g over %u trial(s) -> %s\n", static_cast<unsigned long long>(gen),
                members.c_str(), best->mean(), best->trials, out->c_str());
    return kExitOk;
  });
  cmd->add_option("dir", *dir, "Run directory")->required();
  cmd->add_option("--out", *out, "Network file to write (JSON)")->required();
  cmd->add_option("--generation", *generation, "Generation to take the best from (default: the last)");
  cmd->add_option("--genomes", *genomes_dir, "Also write each population's member to DIR/<population>.json");

  auto experiment_file = std::make_shared<std::string>();
  auto aout = std::make_shared<std::string>();
  auto* as = program.add_command("assemble", "Write an experiment's start controller as a network file", [=] {
    const auto e = evosun::load_experiment(resolve_data_file(*experiment_file));
    evosun::GenomesByPopulation genomes;
    for (const auto& p : e.evolution.populations) genomes.emplace(p.name, &p.start.at(0));
    hinton::NetSpec controller = evosun::assemble(blueprint_of(e), genomes);
    controller.name = std::filesystem::path(*experiment_file).stem().string() + "-start";
    controller.description = "Start controller of " + *experiment_file + " (first start network of every population)";
    write_net(controller, e, *aout);
    std::printf("%zu neurons, %zu synapses -> %s\n", controller.neurons.size(), controller.synapses.size(), aout->c_str());
    return kExitOk;
  });
  as->add_option("experiment", *experiment_file, "Experiment file (YAML)")->required();
  as->add_option("--out", *aout, "Network file to write (JSON)")->required();
}

}  // namespace isee::cli
