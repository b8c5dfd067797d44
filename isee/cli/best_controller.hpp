#pragma once
// The best controller of a generation of a run (isee best, isee report, isee dashboard): the group
// with the best mean fitness over its trials (ties: the earliest task), assembled from its
// populations' networks as evaluated, with the settings it was evolved under and its provenance in
// the metadata, so `isee speed --net FILE` runs it as bred.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "evosun/config/experiment.hpp"
#include "evosun/core/blueprint.hpp"
#include "evosun/store/run_store.hpp"
#include "hinton/core/net_spec.hpp"

namespace isee::cli {

struct BestController {
  std::uint64_t generation = 0;
  hinton::NetSpec controller;                      // assembled, with gait settings and evolved.* metadata
  std::map<std::string, hinton::NetSpec> genomes;  // each population's member, as stored
  std::string members;                             // "population:id,..."
  double fitness = 0;                              // mean over its trials
  unsigned trials = 0;
};

// The experiment's blueprint, or one instance per population when it has none.
evosun::Blueprint blueprint_of(const evosun::Experiment& experiment);

// The recorded experiment of a run (the text it was started with).
evosun::Experiment recorded_experiment(const evosun::RunRecord& record);

// Of `generation` (default: the last evaluated). Throws isee::InputError for a run without that
// generation or with damaged rows.
BestController best_controller(evosun::RunStore& store, std::optional<std::uint64_t> generation = std::nullopt);

// Writes the experiment's gait settings into the network and the network to `path` (JSON).
void write_controller(hinton::NetSpec net, const evosun::Experiment& experiment, const std::string& path);

}  // namespace isee::cli
