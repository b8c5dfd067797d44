// RunStore (DIR/run.db): creation rules, the run record, one transaction per generation with its
// statistics, networks, evaluations and tasks, the checkpoint, events and config changes.
#include <catch2/catch.hpp>

#include <set>

#include "common/app.hpp"
#include "evosun/store/sqlite.hpp"
#include "hinton/io/net_json.hpp"
#include "tests/run/run_fixture.hpp"

using Catch::Matchers::Contains;
using runtest::ScratchDir;

namespace {

std::int64_t count(const std::filesystem::path& db_path, const std::string& sql) {
  evosun::sql::Db db(db_path, false);
  evosun::sql::Statement s(db, sql);
  REQUIRE(s.step());
  return s.int64(0);
}

// One evaluated generation of the FakeSim experiment: its stats and task rows.
struct Generation {
  evosun::GenerationStats stats;
  std::vector<evosun::TaskRecord> tasks;
};

Generation evaluate_one(evosun::Evolution& evo, evosun::InlineEvaluator& evaluator) {
  const auto tasks = evo.tasks();
  const auto outcomes = evaluator.evaluate(tasks);
  for (const auto& r : evosun::credited_results(tasks, outcomes, {})) evo.submit(r);
  Generation g;
  g.tasks = evosun::evaluation_records(tasks, outcomes, evo.state().populations);
  g.stats = evo.advance();
  return g;
}

}  // namespace

TEST_CASE("RunStore::create makes the directory and refuses a second run in it", "[run][store]") {
  ScratchDir tmp("create");
  const auto dir = tmp / "a/b/run1";
  const auto e = runtest::fake_experiment();
  { auto store = evosun::RunStore::create(dir, runtest::record_for(e, "run1")); }
  CHECK(std::filesystem::is_regular_file(dir / "run.db"));
  try {
    evosun::RunStore::create(dir, runtest::record_for(e, "again"));
    FAIL("second create succeeded");
  } catch (const isee::InputError& ex) {
    CHECK_THAT(std::string(ex.what()), Contains("isee resume " + dir.string()) && Contains("already holds a run"));
  }
  // The first run is untouched.
  CHECK(evosun::RunStore::open(dir).record().run_id == "run1");
}

TEST_CASE("RunStore::open of a directory without a run is an InputError", "[run][store][errors]") {
  ScratchDir tmp("open");
  CHECK_THROWS_AS(evosun::RunStore::open(tmp / "missing"), isee::InputError);
  CHECK_THROWS_WITH(evosun::RunStore::open(tmp.path()), Contains("holds no run"));
}

TEST_CASE("RunStore refuses a database of another schema version", "[run][store][errors]") {
  ScratchDir tmp("schema");
  const auto e = runtest::fake_experiment();
  { auto store = evosun::RunStore::create(tmp.path(), runtest::record_for(e, "x")); }
  {
    evosun::sql::Db db(tmp / "run.db", false);
    db.exec("UPDATE meta SET value = '99' WHERE key = 'schema_version'");
  }
  CHECK_THROWS_WITH(evosun::RunStore::open(tmp.path()), Contains("schema version '99'"));
}

TEST_CASE("the run record round-trips through run.db", "[run][store]") {
  ScratchDir tmp("record");
  evosun::RunRecord r;
  r.run_id = "demo-seed5";
  r.experiment_path = "/some/where/exp \"quoted\".yaml";
  r.experiment_yaml = "a: 1\n# ünïcode, 'quotes' and \"more\"\nb: [1, 2]\n";
  r.seed = 18446744073709551615ull;  // above INT64_MAX: stored as text
  r.workers = 7;
  r.generations = 12;
  r.evaluations = 3000;
  r.time_s = 0.1;  // not exactly representable: must come back bit for bit
  r.command_line = "isee run x.yaml --run-dir d --seed 5";
  { auto store = evosun::RunStore::create(tmp / "full", r); }
  CHECK(evosun::RunStore::open(tmp / "full").record() == r);

  evosun::RunRecord bare;
  bare.run_id = "bare";
  { auto store = evosun::RunStore::create(tmp / "bare", bare); }
  const auto back = evosun::RunStore::open(tmp / "bare").record();
  CHECK(back == bare);
  CHECK_FALSE(back.generations);
  CHECK_FALSE(back.time_s);

  // update_budget replaces the budgets (a resume with --generations).
  {
    auto store = evosun::RunStore::open(tmp / "full");
    auto more = r;
    more.generations = 20;
    more.time_s = std::nullopt;
    store.update_budget(more);
    CHECK(store.record() == more);
  }
  const auto updated = evosun::RunStore::open(tmp / "full").record();
  CHECK(updated.generations == 20u);
  CHECK_FALSE(updated.time_s);
  CHECK(updated.experiment_yaml == r.experiment_yaml);
}

TEST_CASE("save_generation stores stats, networks once, evaluations, tasks and the checkpoint", "[run][store]") {
  ScratchDir tmp("gens");
  runtest::FakeRun run;
  evosun::Evolution evo(run.experiment.evolution, run.experiment.seed);
  auto store = evosun::RunStore::create(tmp.path(), runtest::record_for(run.experiment, "gens"));
  CHECK_FALSE(store.load_checkpoint());
  store.save_initial(evo.state());
  CHECK(store.load_checkpoint() == evo.state());
  CHECK(store.evaluations_done() == 0);

  std::vector<Generation> done;
  std::set<std::pair<std::string, std::uint64_t>> individuals;
  std::size_t evaluated_rows = 0;
  std::size_t task_rows = 0;
  for (int g = 0; g < 3; ++g) {
    done.push_back(evaluate_one(evo, run.evaluator));
    store.save_generation(done.back().stats, done.back().tasks, evo.state(), 0.25 * (g + 1));
    CHECK(store.load_checkpoint() == evo.state());
    for (const auto& pop : done.back().stats.evaluated)
      for (const auto& m : pop.members) {
        individuals.insert({pop.name, m.id});
        ++evaluated_rows;
      }
    task_rows += done.back().tasks.size();
  }
  CHECK(store.evaluations_done() == task_rows);

  const auto rows = store.generations();
  REQUIRE(rows.size() == 3);
  for (std::size_t g = 0; g < rows.size(); ++g) {
    const auto& stats = done[g].stats;
    CHECK(rows[g].index == stats.generation);
    CHECK(rows[g].index == g);
    CHECK(rows[g].evaluations == done[g].tasks.size());
    CHECK(rows[g].wall_time_s == 0.25 * static_cast<double>(g + 1));
    REQUIRE(rows[g].populations.size() == stats.populations.size());
    for (std::size_t p = 0; p < stats.populations.size(); ++p) {
      const auto& row = rows[g].populations[p];
      const auto& s = stats.populations[p];
      INFO("generation " << g << " population " << s.name);
      CHECK(row.name == s.name);
      CHECK(row.size == s.size);
      CHECK(row.best == *s.best.fitness);
      CHECK(row.best_system == *s.best.system_fitness);
      CHECK(row.mean == s.mean_fitness);
      CHECK(row.mean_system == s.mean_system_fitness);
      CHECK(row.best_id == s.best.id);
      CHECK(row.best_hidden == s.best_hidden);
      CHECK(row.best_synapses == s.best_synapses);
      CHECK(row.next_size == s.next_size);
    }
  }

  const auto db = tmp / "run.db";
  // Parents are evaluated again every generation, but their network is stored once.
  CHECK(evaluated_rows > individuals.size());
  CHECK(count(db, "SELECT COUNT(*) FROM networks") == static_cast<std::int64_t>(individuals.size()));
  CHECK(count(db, "SELECT COUNT(*) FROM evaluations") == static_cast<std::int64_t>(evaluated_rows));
  CHECK(count(db, "SELECT COUNT(*) FROM tasks") == static_cast<std::int64_t>(task_rows));
  CHECK(count(db, "SELECT COUNT(*) FROM checkpoint") == 1);
  CHECK(count(db, "SELECT generation FROM checkpoint") == 3);
  // Every evaluated individual's network is the genome it was evaluated with.
  for (const auto& g : done)
    for (const auto& pop : g.stats.evaluated)
      for (const auto& m : pop.members) {
        const auto net = store.network(pop.name, m.id);
        REQUIRE(net);
        CHECK(*net == m.genome);
      }
  CHECK_FALSE(store.network("drive", 999999));
  CHECK_FALSE(store.network("nobody", 1));

  // Task rows: the group's members by name, trial seeds, statuses, term values.
  {
    evosun::sql::Db raw(db, false);
    evosun::sql::Statement s(raw,
                             "SELECT members, trial, seed, fitness, status, terms, ticks, worker FROM tasks "
                             "WHERE generation = 0 ORDER BY task_id LIMIT 1");
    REQUIRE(s.step());
    const auto& t = done[0].tasks[0];
    CHECK(s.text(0) == t.members);
    CHECK_THAT(s.text(0), Contains("drive:") && Contains("aux:") && Contains("osc:"));
    CHECK(static_cast<std::uint64_t>(s.int64(1)) == t.trial);
    CHECK(static_cast<std::uint64_t>(s.int64(2)) == t.seed);
    CHECK(s.real(3) == t.fitness);
    CHECK(s.text(4) == "ok");
    CHECK_THAT(s.text(5), Contains("\"signed_square_sum(x)\":") && Contains("\"wiggle\":"));
    CHECK(s.int64(6) == 20);
    CHECK(s.text(7) == "inline");
  }
  // Durability settings.
  {
    evosun::sql::Db raw(db, false);
    evosun::sql::Statement s(raw, "PRAGMA journal_mode");
    REQUIRE(s.step());
    CHECK(s.text(0) == "wal");
  }
}

TEST_CASE("a failing save_generation leaves nothing of that generation", "[run][store]") {
  ScratchDir tmp("atomic");
  runtest::FakeRun run;
  evosun::Evolution evo(run.experiment.evolution, run.experiment.seed);
  auto store = evosun::RunStore::create(tmp.path(), runtest::record_for(run.experiment, "atomic"));
  store.save_initial(evo.state());
  const auto g0 = evaluate_one(evo, run.evaluator);
  store.save_generation(g0.stats, g0.tasks, evo.state(), 1.0);
  const auto after_g0 = evo.state();
  // Generation 1 evaluated, then saved under generation 0's index again: the primary key of
  // `generations` rejects it after nothing else was written.
  auto g1 = evaluate_one(evo, run.evaluator);
  g1.stats.generation = 0;
  CHECK_THROWS(store.save_generation(g1.stats, g1.tasks, evo.state(), 1.0));
  CHECK(store.generations().size() == 1);
  CHECK(store.load_checkpoint() == after_g0);
  CHECK(store.evaluations_done() == g0.tasks.size());
  // A duplicate task id fails late (after stats and evaluations) and is rolled back as a whole.
  auto g1b = g1;
  g1b.stats.generation = 1;
  g1b.tasks.push_back(g1b.tasks.front());
  CHECK_THROWS(store.save_generation(g1b.stats, g1b.tasks, evo.state(), 1.0));
  CHECK(store.generations().size() == 1);
  CHECK(store.load_checkpoint() == after_g0);
  CHECK(count(tmp / "run.db", "SELECT COUNT(*) FROM evaluations WHERE generation = 1") == 0);
  CHECK(count(tmp / "run.db", "SELECT COUNT(*) FROM population_stats WHERE generation = 1") == 0);
  // The correct save then goes through.
  g1.stats.generation = 1;
  store.save_generation(g1.stats, g1.tasks, evo.state(), 1.0);
  CHECK(store.generations().size() == 2);
}

TEST_CASE("events and config changes are recorded", "[run][store]") {
  ScratchDir tmp("events");
  const auto e = runtest::fake_experiment();
  {
    auto store = evosun::RunStore::create(tmp.path(), runtest::record_for(e, "ev"));
    store.add_event(0, "session_start", "threads=2");
    store.add_event(3, "stopped", "");
    store.add_event(3, "session_start", "threads=1");
    store.add_config_change(0, "start: fake.yaml");
    store.add_config_change(3, "resume --generations 9");
    CHECK(store.event_counts() == std::map<std::string, std::uint64_t>{{"session_start", 2}, {"stopped", 1}});
  }
  // Persisted: visible to a new handle.
  auto store = evosun::RunStore::open(tmp.path());
  CHECK(store.event_counts() == std::map<std::string, std::uint64_t>{{"session_start", 2}, {"stopped", 1}});
  evosun::sql::Db raw(tmp / "run.db", false);
  evosun::sql::Statement s(raw, "SELECT generation, what, time FROM config_changes ORDER BY id");
  REQUIRE(s.step());
  CHECK(s.int64(0) == 0);
  CHECK(s.text(1) == "start: fake.yaml");
  CHECK(s.text(2).size() == 20);  // 2024-01-02T03:04:05Z
  REQUIRE(s.step());
  CHECK(s.int64(0) == 3);
  CHECK(s.text(1) == "resume --generations 9");
  CHECK_FALSE(s.step());
  evosun::sql::Statement ev(raw, "SELECT generation, kind, text FROM events ORDER BY id");
  REQUIRE(ev.step());
  CHECK(ev.text(1) == "session_start");
  CHECK(ev.text(2) == "threads=2");
}
