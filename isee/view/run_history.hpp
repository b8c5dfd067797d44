#pragma once
// A run as its pages show it (isee report, isee dashboard): per population and generation the
// best, mean and a quantile band of fitness, system fitness, sizes; throughput and workers over
// wall time; the ledger's events. Read from run.db (read-only; works while the run goes on) and
// turned into JSON by a pure function.
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "evosun/store/run_store.hpp"

namespace isee::view {

struct RunHistory {
  evosun::RunRecord record;
  std::vector<evosun::GenerationRow> generations;
  std::map<std::uint64_t, std::map<std::string, std::vector<double>>> member_fitness;
  std::map<std::uint64_t, std::uint64_t> workers;  // distinct workers per generation
  std::map<std::string, std::uint64_t> event_counts;
  std::vector<evosun::EventRow> events;  // the last ones
};

RunHistory read_history(evosun::RunStore& store);

// Linear-interpolation quantile (q in [0, 1]) of unsorted values; NaN for none.
double quantile(std::vector<double> values, double q);

// {"run": {...}, "populations": [{"name", "generation": [...], "best", "mean", "best_system",
// "mean_system", "q10", "q90", "size", "best_hidden", "best_synapses"}], "throughput":
// {"generation", "wall_s", "evaluations_per_s", "workers"}, "ledger": {"evaluations", "events":
// {kind: count}}, "events": [...]}: deterministic for the same database contents.
nlohmann::json history_json(const RunHistory& history);

}  // namespace isee::view
