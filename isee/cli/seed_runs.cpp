#include "isee/cli/seed_runs.hpp"

#include <fstream>
#include <sstream>

#include "common/paths.hpp"
#include "evosun/run/session.hpp"
#include "isee/cli/best_controller.hpp"
#include "isee/cli/run_inline.hpp"

namespace isee::cli {

namespace fs = std::filesystem;

evosun::Experiment experiment_as_recorded(const std::string& experiment) {
  const auto path = resolve_data_file(experiment);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  if (!in) throw InputError("cannot read experiment '" + path.string() + "'");
  return evosun::parse_experiment(text.str(), path.string(), path.parent_path(), false);
}

fs::path seed_dir(const std::string& run_dir, std::uint64_t seed) {
  return fs::path(run_dir) / ("seed-" + std::to_string(seed));
}

// Start network files are compared by the experiment's settings, not by their contents; seed,
// budget and worker count may differ.
void run_seed(const SeedRunArgs& a, std::uint64_t seed, const fs::path& dir) {
  const auto wanted = experiment_as_recorded(a.experiment);
  if (fs::exists(dir / "run.db")) {
    auto store = evosun::RunStore::open(dir);
    auto recorded = recorded_experiment(store.record());
    recorded.seed = wanted.seed;
    recorded.budget = wanted.budget;
    recorded.workers = wanted.workers;
    if (!(recorded == wanted))
      throw InputError("'" + dir.string() + "' holds a run of another experiment (" + store.record().experiment_path +
                       "); give another --run-dir");
    if (store.record().seed != seed)
      throw InputError("'" + dir.string() + "' holds the run of seed " + std::to_string(store.record().seed) +
                       ", not " + std::to_string(seed));
    if (a.no_run || evosun::preview_resume(dir.string(), a.generations).finished) return;
    auto session = evosun::resume_session(dir.string(), a.generations);
    run_inline(session);
    return;
  }
  if (a.no_run) throw InputError("no run of seed " + std::to_string(seed) + " in '" + dir.string() + "' (--no-run)");
  evosun::NewRunArgs n;
  n.config = a.experiment;
  n.run_dir = dir.string();
  n.seed = seed;
  n.generations = a.generations;
  n.workers = a.threads;
  n.command_line = a.command + " " + a.experiment + " (seed " + std::to_string(seed) + ")";
  auto session = evosun::start_session(n);
  run_inline(session);
}

}  // namespace isee::cli
