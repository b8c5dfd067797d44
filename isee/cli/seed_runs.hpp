#pragma once
// One run of an experiment per seed, in DIR/seed-<s>, evaluated in this process, one seed after the
// other (isee replicate, isee solve): a new run is started, a stopped or shorter one resumed, a
// finished one left alone. A directory holding a run of another experiment or seed is refused, so
// seeds are never mixed.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "evosun/config/experiment.hpp"

namespace isee::cli {

struct SeedRunArgs {
  std::string experiment;  // the file as given
  std::string command;     // "isee replicate", recorded as the run's command line
  std::optional<std::uint64_t> generations;
  unsigned threads = 2;
  bool no_run = false;  // only check that the run is there
};

// The experiment as a run records it (start networks not read: the run's checkpoint has them).
evosun::Experiment experiment_as_recorded(const std::string& experiment);

std::filesystem::path seed_dir(const std::string& run_dir, std::uint64_t seed);

// Throws isee::InputError for a directory of another run, or for a missing run with no_run.
void run_seed(const SeedRunArgs& args, std::uint64_t seed, const std::filesystem::path& dir);

}  // namespace isee::cli
