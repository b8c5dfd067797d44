// `isee solve EXPERIMENT --seeds 1,2,3 --run-dir DIR [--generations G] [--threads N] [--no-run]
// [--json]`: one run of an experiment with a budget.fitness (the fitness that counts as solved,
// e.g. experiments/double-pole.yaml) per seed, then the evaluations each took to solve it and their
// median and range over the seeds (isee/cli/solve.hpp). Runs are kept in DIR/seed-<s>; run it again
// to continue, --no-run measures what is there.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "isee/analysis/spread.hpp"
#include "isee/cli/commands.hpp"
#include "isee/cli/run_inline.hpp"
#include "isee/cli/seed_runs.hpp"
#include "isee/cli/solve.hpp"

namespace isee::cli {
namespace {

using nlohmann::json;

struct SolveArgs {
  SeedRunArgs run{"", "isee solve"};
  std::string run_dir;
  std::vector<std::uint64_t> seeds;
  bool json_out = false;
};

json spread_json(const analysis::Spread& s) {
  return {{"n", s.n}, {"median", s.median}, {"min", s.min}, {"max", s.max}};
}

struct Summary {
  std::size_t solved = 0;
  analysis::Spread evaluations, generations, wall_s;
};

// Median and range over the seeds that solved it; `solved` says how many did.
Summary summarize(const std::vector<SolveReport>& reports) {
  std::vector<double> e, g, w;
  for (const auto& r : reports)
    if (r.solved) {
      e.push_back(static_cast<double>(r.solved->evaluations));
      g.push_back(static_cast<double>(r.solved->generation + 1));
      w.push_back(r.solved->wall_s);
    }
  return {e.size(), analysis::spread(e), analysis::spread(g), analysis::spread(w)};
}

json report_json(const SolveReport& r) {
  json j = {{"seed", r.seed},
            {"generations", r.generations},
            {"evaluations", r.evaluations},
            {"wall_s", r.wall_s},
            {"best_fitness", r.best_fitness}};
  if (r.solved)
    j["solved"] = {{"generation", r.solved->generation}, {"evaluations", r.solved->evaluations},
                   {"wall_s", r.solved->wall_s},         {"solver", r.solved->solver},
                   {"hidden", r.solved->size.hidden},    {"synapses", r.solved->size.synapses}};
  else
    j["solved"] = nullptr;
  return j;
}

void print_table(const SolveArgs& a, double target, const std::vector<SolveReport>& reports) {
  std::printf("%s, %zu seed(s); solved: an evaluation with fitness >= %g (budget.fitness)\n", a.run.experiment.c_str(),
              reports.size(), target);
  std::printf("%6s %8s %16s %9s  %s\n", "seed", "gens", "evals to solve", "wall s", "solver (hidden, synapses)");
  for (const auto& r : reports) {
    if (r.solved)
      std::printf("%6llu %8llu %16llu %9.1f  %s (%zu, %zu)\n", static_cast<unsigned long long>(r.seed),
                  static_cast<unsigned long long>(r.solved->generation + 1),
                  static_cast<unsigned long long>(r.solved->evaluations), r.solved->wall_s, r.solved->solver.c_str(),
                  r.solved->size.hidden, r.solved->size.synapses);
    else
      std::printf("%6llu %8llu %16s %9.1f  not solved after %llu evaluations; best fitness %g\n",
                  static_cast<unsigned long long>(r.seed), static_cast<unsigned long long>(r.generations), "-",
                  r.wall_s, static_cast<unsigned long long>(r.evaluations), r.best_fitness);
  }
  const auto s = summarize(reports);
  if (s.solved == 0) {
    std::printf("solved by none of the %zu seeds\n", reports.size());
    return;
  }
  std::printf("solved by %zu of %zu seeds; median (range) over them:\n", s.solved, reports.size());
  std::printf("  evaluations to solve   %.0f (%.0f to %.0f)\n", s.evaluations.median, s.evaluations.min,
              s.evaluations.max);
  std::printf("  generations            %.0f (%.0f to %.0f)\n", s.generations.median, s.generations.min,
              s.generations.max);
  std::printf("  wall time              %.1f s (%.1f to %.1f)\n", s.wall_s.median, s.wall_s.min, s.wall_s.max);
}

}  // namespace

void add_solve_command(Program& program) {
  auto a = std::make_shared<SolveArgs>();
  auto* cmd = program.add_command(
      "solve", "Run an experiment with a fitness target over several seeds: evaluations to solve, median and range",
      [a] {
        if (a->seeds.empty()) throw InputError("--seeds needs at least one seed");
        const auto experiment = experiment_as_recorded(a->run.experiment);
        if (!experiment.budget.fitness)
          throw InputError(a->run.experiment +
                           ": has no budget.fitness; isee solve needs the fitness that counts as solved");
        const double target = *experiment.budget.fitness;
        std::vector<SolveReport> reports;
        for (const auto seed : a->seeds) {
          const auto dir = seed_dir(a->run_dir, seed);
          run_seed(a->run, seed, dir);
          if (inline_run_interrupted()) {
            spdlog::info("stopped; continue with the same command");
            return kExitFailure;
          }
          auto store = evosun::RunStore::open(dir);
          reports.push_back(measure_solve(store, target));
        }
        if (a->json_out) {
          json out = {{"experiment", a->run.experiment}, {"target_fitness", target}, {"seeds", json::array()}};
          for (const auto& r : reports) out["seeds"].push_back(report_json(r));
          const auto s = summarize(reports);
          out["summary"] = {{"solved", s.solved},
                            {"evaluations", spread_json(s.evaluations)},
                            {"generations", spread_json(s.generations)},
                            {"wall_s", spread_json(s.wall_s)}};
          std::printf("%s\n", out.dump(2).c_str());
        } else {
          print_table(*a, target, reports);
        }
        return kExitOk;
      });
  cmd->add_option("experiment", a->run.experiment, "Experiment file (YAML) with a budget.fitness")->required();
  cmd->add_option("--seeds", a->seeds, "Seeds, e.g. 1,2,3")->delimiter(',')->required();
  cmd->add_option("--run-dir", a->run_dir, "Directory of the runs (one seed-<s> directory each)")->required();
  cmd->add_option("--generations", a->run.generations, "Generation budget per seed (default: the experiment's)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{10'000'000}));
  cmd->add_option("--threads", a->run.threads, "Simulator threads of a new run")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  cmd->add_flag("--no-run", a->run.no_run, "Measure the runs in DIR as they are, without running");
  cmd->add_flag("--json", a->json_out, "Print JSON");
}

}  // namespace isee::cli
