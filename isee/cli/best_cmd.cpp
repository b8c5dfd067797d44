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
#include "isee/cli/best_controller.hpp"
#include "isee/cli/commands.hpp"

namespace isee::cli {

void add_best_command(Program& program) {
  auto dir = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto generation = std::make_shared<std::optional<std::uint64_t>>();
  auto genomes_dir = std::make_shared<std::string>();
  auto* cmd = program.add_command("best", "Write the best controller of a run as a network file", [=] {
    auto store = evosun::RunStore::open(*dir);
    const auto best = best_controller(store, *generation);
    const auto experiment = recorded_experiment(store.record());
    const auto& rec = store.record();
    const auto gen = best.generation;
    const auto& controller = best.controller;
    auto nets = best.genomes;
    const auto& members = best.members;
    write_controller(controller, experiment, *out);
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
                members.c_str(), best.fitness, best.trials, out->c_str());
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
    write_controller(controller, e, *aout);
    std::printf("%zu neurons, %zu synapses -> %s\n", controller.neurons.size(), controller.synapses.size(),
                aout->c_str());
    return kExitOk;
  });
  as->add_option("experiment", *experiment_file, "Experiment file (YAML)")->required();
  as->add_option("--out", *aout, "Network file to write (JSON)")->required();
}

}  // namespace isee::cli
