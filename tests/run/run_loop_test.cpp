// The generation loop: budgets, stop requests between generations, cancellation inside one, and
// the determinism of resuming from the store (a new Evolution from load_checkpoint(), a new
// store handle) against a run that never stopped.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <vector>

#include "evosun/store/sqlite.hpp"
#include "tests/run/run_fixture.hpp"

using evosun::Budget;
using evosun::budget_reached;
using evosun::RunEnd;
using runtest::ScratchDir;

namespace {

// Runs the FakeSim experiment in `dir` from the checkpoint there (or a new run) up to `budget`.
RunEnd run_in(const std::filesystem::path& dir, const Budget& budget, evosun::RunHooks hooks = {}) {
  runtest::FakeRun run;
  runtest::FakeClock clock;
  if (!hooks.clock) hooks.clock = clock.hooks().clock;
  if (!std::filesystem::exists(dir / "run.db")) {
    auto store = evosun::RunStore::create(dir, runtest::record_for(run.experiment, "loop"));
    evosun::Evolution evo(run.experiment.evolution, run.experiment.seed);
    store.save_initial(evo.state());
    return evosun::run_generations(evo, run.evaluator, run.combining(), store, budget, hooks);
  }
  auto store = evosun::RunStore::open(dir);
  auto state = store.load_checkpoint();
  REQUIRE(state);
  evosun::Evolution evo(std::move(*state));
  return evosun::run_generations(evo, run.evaluator, run.combining(), store, budget, hooks);
}

std::int64_t count(const std::filesystem::path& db, const std::string& sql) {
  evosun::sql::Db raw(db, false);
  evosun::sql::Statement s(raw, sql);
  REQUIRE(s.step());
  return s.int64(0);
}

}  // namespace

TEST_CASE("budget_reached: each budget alone and together", "[run][loop]") {
  CHECK_FALSE(budget_reached(Budget{}, 1000000, 1000000, 1e9));
  const Budget gens{3, std::nullopt, std::nullopt};
  CHECK_FALSE(budget_reached(gens, 2, 0, 0));
  CHECK(budget_reached(gens, 3, 0, 0));
  CHECK(budget_reached(gens, 4, 0, 0));
  const Budget evals{std::nullopt, 100, std::nullopt};
  CHECK_FALSE(budget_reached(evals, 50, 99, 0));
  CHECK(budget_reached(evals, 0, 100, 0));
  const Budget time{std::nullopt, std::nullopt, 1.5};
  CHECK_FALSE(budget_reached(time, 50, 50, 1.49));
  CHECK(budget_reached(time, 0, 0, 1.5));
  const Budget all{10, 100, 2.0};
  CHECK_FALSE(budget_reached(all, 9, 99, 1.9));
  CHECK(budget_reached(all, 10, 0, 0));
  CHECK(budget_reached(all, 0, 100, 0));
  CHECK(budget_reached(all, 0, 0, 2.0));
  CHECK(budget_reached(Budget{0, std::nullopt, std::nullopt}, 0, 0, 0));
  const Budget solved{std::nullopt, std::nullopt, std::nullopt, 100.0};
  CHECK_FALSE(budget_reached(solved, 50, 50, 50));  // no evaluation yet
  CHECK_FALSE(budget_reached(solved, 50, 50, 50, 99.9));
  CHECK(budget_reached(solved, 0, 0, 0, 100.0));
}

TEST_CASE("run_generations: budget.fitness stops after the generation of a solver, also on resume", "[run][loop]") {
  ScratchDir tmp("solve");
  REQUIRE(run_in(tmp / "free", Budget{6, {}, {}}) == RunEnd::Budget);
  // The target: the best evaluation of generation 3, which earlier generations did not reach.
  evosun::sql::Db db(tmp / "free/run.db", false);
  auto best_of = [&](int g) {
    evosun::sql::Statement s(db, "SELECT MAX(fitness) FROM tasks WHERE generation = " + std::to_string(g));
    REQUIRE(s.step());
    return s.real(0);
  };
  double best = best_of(0);
  for (int g = 1; g < 6; ++g) best = std::max(best, best_of(g));
  // Reached in generation 0: the run stops after it, and a resume does nothing more.
  CHECK(run_in(tmp / "solve", Budget{100, {}, {}, best_of(0)}) == RunEnd::Budget);
  auto store = evosun::RunStore::open(tmp / "solve");
  CHECK(store.generations().size() == 1);
  CHECK(store.best_task_fitness() == best_of(0));
  CHECK(run_in(tmp / "solve", Budget{100, {}, {}, best_of(0)}) == RunEnd::Budget);
  CHECK(evosun::RunStore::open(tmp / "solve").generations().size() == 1);
  // Never reached: the generation budget ends the run, as without a target.
  CHECK(run_in(tmp / "unsolved", Budget{6, {}, {}, best + 1}) == RunEnd::Budget);
  CHECK(evosun::RunStore::open(tmp / "unsolved").generations().size() == 6);
  CHECK(evosun::RunStore::open(tmp / "unsolved").best_task_fitness() == best);
  // A fresh store knows no best.
  ScratchDir none("solve0");
  auto empty = evosun::RunStore::create(none.path(), runtest::record_for(runtest::FakeRun{}.experiment, "x"));
  CHECK(empty.best_task_fitness() == -std::numeric_limits<double>::infinity());
}

TEST_CASE("run_generations: 4 generations at once equal 2 + resume + 2, bit for bit", "[run][loop]") {
  ScratchDir tmp("resume");
  CHECK(run_in(tmp / "straight", Budget{4, {}, {}}) == RunEnd::Budget);
  CHECK(run_in(tmp / "split", Budget{2, {}, {}}) == RunEnd::Budget);
  CHECK(evosun::RunStore::open(tmp / "split").generations().size() == 2);
  CHECK(run_in(tmp / "split", Budget{4, {}, {}}) == RunEnd::Budget);
  // Already at the budget: nothing more happens.
  CHECK(run_in(tmp / "split", Budget{4, {}, {}}) == RunEnd::Budget);

  auto straight = evosun::RunStore::open(tmp / "straight");
  auto split = evosun::RunStore::open(tmp / "split");
  const auto a = straight.generations();
  REQUIRE(a.size() == 4);
  runtest::check_rows_equal(a, split.generations());
  CHECK(straight.load_checkpoint() == split.load_checkpoint());
  CHECK(straight.evaluations_done() == split.evaluations_done());
  // The generations differ from one another (the comparison is not vacuous).
  CHECK((a[0].populations[0].best != a[3].populations[0].best || a[0].populations[0].mean != a[3].populations[0].mean));
  // Same tasks, same seeds, same fitness in both runs.
  CHECK(count(tmp / "straight/run.db", "SELECT COUNT(*) FROM tasks") ==
        count(tmp / "split/run.db", "SELECT COUNT(*) FROM tasks"));
  evosun::sql::Db da(tmp / "straight/run.db", false);
  evosun::sql::Db db(tmp / "split/run.db", false);
  const char* q = "SELECT generation, task_id, members, seed, fitness, terms FROM tasks ORDER BY generation, task_id";
  evosun::sql::Statement sa(da, q);
  evosun::sql::Statement sb(db, q);
  std::size_t rows = 0;
  while (sa.step()) {
    REQUIRE(sb.step());
    CHECK(sa.int64(1) == sb.int64(1));
    CHECK(sa.text(2) == sb.text(2));
    CHECK(sa.int64(3) == sb.int64(3));
    CHECK(sa.real(4) == sb.real(4));
    CHECK(sa.text(5) == sb.text(5));
    ++rows;
  }
  CHECK_FALSE(sb.step());
  CHECK(rows > 0);
}

TEST_CASE("run_generations: a stop request ends the run before the next generation", "[run][loop]") {
  ScratchDir tmp("stop");
  std::uint64_t generations_seen = 0;
  evosun::RunHooks hooks;
  hooks.on_generation = [&](const evosun::RunProgress& p) {
    CHECK(p.stats.generation == generations_seen);
    ++generations_seen;
    CHECK(p.evaluations_total > 0);
  };
  hooks.stop_requested = [&] { return generations_seen >= 2; };
  CHECK(run_in(tmp.path(), Budget{10, {}, {}}, hooks) == RunEnd::Stopped);
  CHECK(generations_seen == 2);
  auto store = evosun::RunStore::open(tmp.path());
  CHECK(store.generations().size() == 2);
  CHECK(store.load_checkpoint()->generation == 2);

  SECTION("a stop before the first generation saves nothing") {
    ScratchDir none("stop0");
    evosun::RunHooks at_once;
    at_once.stop_requested = [] { return true; };
    CHECK(run_in(none.path(), Budget{}, at_once) == RunEnd::Stopped);
    auto s = evosun::RunStore::open(none.path());
    CHECK(s.generations().empty());
    CHECK(s.load_checkpoint()->generation == 0);
  }
  SECTION("the budget wins over a stop request when both hold") {
    ScratchDir both("stopbudget");
    evosun::RunHooks at_once;
    at_once.stop_requested = [] { return true; };
    CHECK(run_in(both.path(), Budget{0, {}, {}}, at_once) == RunEnd::Budget);
  }
}

TEST_CASE("run_generations: a cancelled evaluation stops with nothing saved for that generation", "[run][loop]") {
  ScratchDir tmp("cancel");
  runtest::FakeRun run;
  runtest::FakeClock clock;
  auto store = evosun::RunStore::create(tmp / "cancelled", runtest::record_for(run.experiment, "cancel"));
  evosun::Evolution evo(run.experiment.evolution, run.experiment.seed);
  store.save_initial(evo.state());
  // Cancel in the middle of generation 1 (after some ticks of it).
  std::uint64_t generations = 0;
  int polls_in_gen1 = 0;
  auto hooks = clock.hooks();
  hooks.stop_evaluation = [&] { return generations == 1 && ++polls_in_gen1 > 5; };
  hooks.on_generation = [&](const evosun::RunProgress&) { ++generations; };
  CHECK(evosun::run_generations(evo, run.evaluator, run.combining(), store, Budget{3, {}, {}}, hooks) ==
        RunEnd::Stopped);
  CHECK(polls_in_gen1 == 6);
  CHECK(run.sim.open() == 0);  // the aborted episodes were closed
  CHECK(store.generations().size() == 1);
  const auto checkpoint = store.load_checkpoint();
  REQUIRE(checkpoint);
  CHECK(checkpoint->generation == 1);
  for (const auto& r : checkpoint->results) CHECK_FALSE(r.has_value());
  CHECK(count(tmp / "cancelled/run.db", "SELECT COUNT(*) FROM tasks WHERE generation = 1") == 0);
  CHECK(count(tmp / "cancelled/run.db", "SELECT COUNT(*) FROM evaluations WHERE generation = 1") == 0);
  const auto done_after_gen0 = store.evaluations_done();
  CHECK(done_after_gen0 == static_cast<std::uint64_t>(count(tmp / "cancelled/run.db", "SELECT COUNT(*) FROM tasks")));

  // Continuing from the checkpoint gives the run that was never cancelled.
  CHECK(run_in(tmp / "cancelled", Budget{3, {}, {}}) == RunEnd::Budget);
  CHECK(run_in(tmp / "straight", Budget{3, {}, {}}) == RunEnd::Budget);
  runtest::check_rows_equal(evosun::RunStore::open(tmp / "straight").generations(),
                            evosun::RunStore::open(tmp / "cancelled").generations());
}

TEST_CASE("run_generations: evaluation and time budgets", "[run][loop]") {
  ScratchDir tmp("budgets");
  // Evaluations count over sessions (from the store): one task more than generation 0 has
  // means a second generation, then stop.
  REQUIRE(run_in(tmp / "evals", Budget{1, {}, {}}) == RunEnd::Budget);
  const auto gen0_tasks = evosun::RunStore::open(tmp / "evals").evaluations_done();
  REQUIRE(gen0_tasks > 0);
  CHECK(run_in(tmp / "evals", Budget{{}, gen0_tasks + 1, {}}) == RunEnd::Budget);
  CHECK(evosun::RunStore::open(tmp / "evals").generations().size() == 2);
  CHECK(run_in(tmp / "evals", Budget{{}, gen0_tasks + 1, {}}) == RunEnd::Budget);
  CHECK(evosun::RunStore::open(tmp / "evals").generations().size() == 2);

  // Time is per session: a clock that advances 10 s per generation, budget 15 s -> 2 generations.
  runtest::FakeClock clock;
  auto hooks = clock.hooks();
  hooks.on_generation = [&](const evosun::RunProgress& p) {
    CHECK(p.generation_wall_s == 0.0);
    clock.now += 10;
  };
  CHECK(run_in(tmp / "time", Budget{{}, {}, 15.0}, hooks) == RunEnd::Budget);
  CHECK(evosun::RunStore::open(tmp / "time").generations().size() == 2);
  CHECK(run_in(tmp / "time", Budget{{}, {}, 15.0}, hooks) == RunEnd::Budget);
  CHECK(evosun::RunStore::open(tmp / "time").generations().size() == 4);
}

TEST_CASE("combine: sum: ENS3 sees the trial mean times the trial count", "[run][loop]") {
  runtest::FakeRun run;
  REQUIRE(run.experiment.evolution.trials == 2);
  evosun::Evolution by_mean(run.experiment.evolution, run.experiment.seed);
  evosun::Evolution by_sum(run.experiment.evolution, run.experiment.seed);
  const auto tasks = by_mean.tasks();
  REQUIRE(tasks == by_sum.tasks());
  const auto outcomes = run.evaluator.evaluate(tasks);
  const auto mean_results = evosun::credited_results(tasks, outcomes, {hinton::Combine::Mean, 2});
  const auto sum_results = evosun::credited_results(tasks, outcomes, {hinton::Combine::Sum, 2});
  REQUIRE(mean_results.size() == sum_results.size());
  bool nonzero = false;
  for (std::size_t i = 0; i < tasks.size(); ++i) {
    CHECK(sum_results[i].task == mean_results[i].task);
    CHECK(sum_results[i].fitness == 2.0 * mean_results[i].fitness);
    CHECK(mean_results[i].fitness == outcomes[i].result.fitness);
    nonzero = nonzero || mean_results[i].fitness != 0.0;
  }
  CHECK(nonzero);
  // The stored task rows keep the evaluator's own (unscaled) fitness.
  const auto rows = evosun::evaluation_records(tasks, outcomes, by_mean.state().populations);
  REQUIRE(rows.size() == tasks.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(rows[i].fitness == outcomes[i].result.fitness);
    CHECK(rows[i].worker == "inline");
    CHECK(rows[i].task_id == tasks[i].id);
  }
  // Credited fitness: every individual's mean over its two trials, doubled.
  for (const auto& r : mean_results) by_mean.submit(r);
  for (const auto& r : sum_results) by_sum.submit(r);
  const auto a = by_mean.advance();
  const auto b = by_sum.advance();
  for (std::size_t p = 0; p < a.evaluated.size(); ++p)
    for (std::size_t k = 0; k < a.evaluated[p].members.size(); ++k)
      CHECK(*b.evaluated[p].members[k].fitness == 2.0 * *a.evaluated[p].members[k].fitness);

  // The scaling itself, for another trial count.
  evosun::EvalTask t;
  t.id = 9;
  std::vector<evosun::TaskOutcome> one(1);
  one[0].result.task_id = 9;
  one[0].result.fitness = 1.25;
  CHECK(evosun::credited_results({&t, 1}, one, {hinton::Combine::Sum, 3})[0].fitness == 3.75);
  CHECK(evosun::credited_results({&t, 1}, one, {hinton::Combine::Mean, 3})[0].fitness == 1.25);
  CHECK(evosun::credited_results({&t, 1}, one, {hinton::Combine::Sum, 3})[0].task == 9);
}

TEST_CASE("credited_results refuses failed, non-finite and misplaced outcomes", "[run][loop][errors]") {
  evosun::EvalTask t;
  t.id = 4;
  t.generation = 2;
  std::vector<evosun::TaskOutcome> o(1);
  auto& r = o[0].result;
  r.task_id = 4;
  r.status = hinton::EvalStatus::Error;
  r.error = "no channel v.cmd";
  const auto credit = [&] { return evosun::credited_results({&t, 1}, o, {})[0]; };
  CHECK_THROWS_WITH(
      credit(), Catch::Matchers::Contains("task 4 of generation 2") && Catch::Matchers::Contains("no channel v.cmd"));
  r.status = hinton::EvalStatus::Ok;
  r.fitness = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(credit(), Catch::Matchers::Contains("non-finite"));
  // A fall is a result like any other.
  r.status = hinton::EvalStatus::Fell;
  r.fitness = -2;
  CHECK(credit().fitness == -2);
  // An outcome in the wrong place, or one missing, is the evaluator's bug: refused.
  r.task_id = 5;
  CHECK_THROWS_WITH(credit(), Catch::Matchers::Contains("task 5 in the place of task 4"));
  CHECK_THROWS_WITH(evosun::credited_results({&t, 1}, {}, {}), Catch::Matchers::Contains("0 outcomes for 1 tasks"));
}
