#pragma once
// DIR/run.db: everything about one run (schema in docs/rundb.md). One transaction per generation
// holds its statistics, every evaluated individual (networks stored once, when born), every task
// result with its fitness terms, and the checkpoint of the next generation.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "evosun/core/evolution_state.hpp"
#include "evosun/store/sqlite.hpp"

namespace evosun {

// What a run was started with (and what `isee resume` restarts it with).
struct RunRecord {
  std::string run_id;           // random-free: derived from seed and creation time by the caller
  std::string experiment_path;  // as given
  std::string experiment_yaml;  // the file's text at start
  std::uint64_t seed = 0;
  unsigned workers = 1;
  std::optional<std::uint64_t> generations;  // budgets in force (overrides included)
  std::optional<std::uint64_t> evaluations;
  std::optional<double> time_s;
  std::string command_line;  // the command that created the run
  bool operator==(const RunRecord&) const = default;
};

struct TaskRecord {
  std::uint64_t task_id = 0;
  std::string members;  // "population:id,..." of the group
  std::uint32_t trial = 0;
  std::uint64_t seed = 0;
  double fitness = 0.0;
  std::string status;  // ok, fell, aborted, error
  std::string terms_json;
  std::uint64_t ticks = 0;
  std::string worker;  // who evaluated it ("inline" in process)
};

// One row of the events table (docs/rundb.md): what happened to the run, in order.
struct EventRow {
  std::string time;  // UTC, wall clock
  std::uint64_t generation = 0;
  std::string kind, text;
};

// One row of `isee stats`: deterministic values only.
struct PopulationRow {
  std::string name;
  std::uint64_t size = 0;
  double best = 0, best_system = 0, mean = 0, mean_system = 0;
  std::uint64_t best_id = 0, best_hidden = 0, best_synapses = 0, next_size = 0;
};
struct GenerationRow {
  std::uint64_t index = 0;
  std::vector<PopulationRow> populations;
  double wall_time_s = 0;  // not deterministic: kept apart from the statistics
  std::uint64_t evaluations = 0;
};

class RunStore {
 public:
  // A new run in `dir` (created if needed). Throws isee::InputError if dir already holds a run.
  static RunStore create(const std::filesystem::path& dir, const RunRecord& record);
  // The run in `dir`. Throws isee::InputError if there is none.
  static RunStore open(const std::filesystem::path& dir);

  const RunRecord& record() const { return record_; }
  void update_budget(const RunRecord& record);  // a resume with new budgets

  void add_event(std::uint64_t generation, const std::string& kind, const std::string& text);
  void add_config_change(std::uint64_t generation, const std::string& what);

  // The generation `stats.generation` is done; `next` is the state that continues the run.
  void save_generation(const GenerationStats& stats, const std::vector<TaskRecord>& tasks, const EvolutionState& next,
                       double wall_time_s);

  // The state to continue from: the latest checkpoint, or nullopt before the first generation.
  std::optional<EvolutionState> load_checkpoint();
  // The state a new run starts with (saved before the first generation is evaluated).
  void save_initial(const EvolutionState& state);

  std::vector<GenerationRow> generations();
  std::uint64_t evaluations_done();
  // The best fitness of any task so far (-infinity before the first): for budget.fitness.
  double best_task_fitness();
  std::map<std::string, std::uint64_t> event_counts();
  // The last `limit` events, oldest first.
  std::vector<EventRow> events(std::size_t limit);
  // Every evaluated member's credited fitness (members without a credited task left out), by
  // generation and population: for quantiles of a generation's fitness.
  std::map<std::uint64_t, std::map<std::string, std::vector<double>>> member_fitness();
  // Distinct workers that returned a task of each generation.
  std::map<std::uint64_t, std::uint64_t> workers_per_generation();
  // (generation, what) of every recorded config change, oldest first.
  std::vector<std::pair<std::uint64_t, std::string>> config_changes();

  // The tasks of one generation (worker and terms included), by task id.
  std::vector<TaskRecord> tasks(std::uint64_t generation);
  // Network of an individual ("population", id), as stored when it was born.
  std::optional<hinton::NetSpec> network(const std::string& population, std::uint64_t id);

 private:
  RunStore(sql::Db db, RunRecord record) : db_(std::move(db)), record_(std::move(record)) {}
  sql::Db db_;
  RunRecord record_;
};

}  // namespace evosun
