// `isee solve` on the double pole with velocities (experiments/double-pole.yaml), through the built
// binaries: it solves on seeds 1 and 2 in seconds, counts the evaluations as the run database has
// them, the solver balances 100,000 steps when evaluated on its own, a farm of processes runs the
// cart-pole bit-identically to the in-process run, and an experiment without a fitness target is
// refused.
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "tests/run/cli_util.hpp"

using Catch::Matchers::Contains;
using runtest::quoted;
using runtest::run_isee;
using runtest::ScratchDir;

namespace {

std::string double_pole() { return quoted(std::string(ISEE_SOURCE_DIR) + "/experiments/double-pole.yaml"); }

runtest::CommandResult run_hinton(const ScratchDir& tmp, const std::string& args) {
  const auto out = tmp / "hinton.out";
  const std::string cmd =
      quoted(std::string(ISEE_BIN_DIR) + "/hinton") + " " + args + " >" + quoted(out.string()) + " 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, runtest::read_file(out), ""};
}

}  // namespace

TEST_CASE("isee solve: the double pole solved over two seeds, evaluations counted as the run has them",
          "[run][solve]") {
  ScratchDir tmp("solve");
  const auto dir = (tmp / "runs").string();
  const auto r =
      run_isee(tmp, "solve " + double_pole() + " --seeds 1,2 --run-dir " + quoted(dir) + " --threads 1 --json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["target_fitness"] == 100000.0);
  REQUIRE(j["seeds"].size() == 2);
  CHECK(j["summary"]["solved"] == 2);
  for (const auto& s : j["seeds"]) {
    INFO(s.dump());
    REQUIRE(s["solved"].is_object());
    CHECK(s["best_fitness"] == 100000.0);
    // The run stopped after the solving generation: its evaluations are all the run made.
    CHECK(s["solved"]["evaluations"] == s["evaluations"]);
    CHECK(s["solved"]["generation"].get<int>() + 1 == s["generations"].get<int>());
    const std::string seed_dir = dir + "/seed-" + std::to_string(s["seed"].get<int>());
    // Independently: the generations' evaluations as isee stats prints them.
    const auto stats = nlohmann::json::parse(run_isee(tmp, "stats --json " + quoted(seed_dir)).out);
    std::uint64_t sum = 0;
    for (const auto& t : stats["timing"]) sum += t["evaluations"].get<std::uint64_t>();
    CHECK(s["evaluations"] == sum);
    // The best controller of the run balances the poles for 100,000 steps, evaluated on its own.
    const auto best = (tmp / "best.json").string();
    REQUIRE(run_isee(tmp, "best " + quoted(seed_dir) + " --out " + quoted(best)).code == 0);
    const auto eval = run_hinton(tmp, "eval --net " + quoted(best) + " --steps 100000 --fitness sum:balanced --json");
    INFO(eval.out);
    REQUIRE(eval.code == 0);
    CHECK_THAT(eval.out, Contains("\"fitness\": 100000,") && Contains("\"robot\": \"double-pole\""));
    // The run's report: the course and the gait checks do not apply to a cart-pole and say why;
    // the replay is there.
    const auto page = (tmp / "report.html").string();
    const auto report = run_isee(tmp, "report " + quoted(seed_dir) + " --out " + quoted(page));
    INFO(report.err);
    REQUIRE(report.code == 0);
    const auto html = runtest::read_file(page);
    CHECK_THAT(html, Contains("the simulator has no observable") && Contains("isee-replay-data"));
    CHECK_THAT(html, Contains("\"robot\":\"double-pole\""));
  }
  const auto s = j["summary"]["evaluations"];
  CHECK(s["n"] == 2);
  CHECK(s["min"].get<double>() <= s["median"].get<double>());
  CHECK(s["median"].get<double>() <= s["max"].get<double>());

  SECTION("--no-run measures the same runs again; the table says it in words") {
    const auto again =
        run_isee(tmp, "solve " + double_pole() + " --seeds 1,2 --run-dir " + quoted(dir) + " --no-run --json");
    REQUIRE(again.code == 0);
    auto a = nlohmann::json::parse(again.out), b = j;
    for (auto* x : {&a, &b})
      for (auto& seed : (*x)["seeds"]) {
        seed.erase("wall_s");
        seed["solved"].erase("wall_s");
      }
    a["summary"].erase("wall_s");
    b["summary"].erase("wall_s");
    CHECK(a == b);
    const auto table = run_isee(tmp, "solve " + double_pole() + " --seeds 1,2 --run-dir " + quoted(dir) + " --no-run");
    REQUIRE(table.code == 0);
    CHECK_THAT(table.out, Contains("solved by 2 of 2 seeds") && Contains("evaluations to solve"));
  }
  SECTION("a seed not yet run is an error with --no-run; an experiment without a target is refused") {
    const auto missing = run_isee(tmp, "solve " + double_pole() + " --seeds 3 --run-dir " + quoted(dir) + " --no-run");
    CHECK(missing.code == 1);
    CHECK_THAT(missing.err, Contains("no run of seed 3"));
    const auto no_target = run_isee(tmp, "solve " + quoted(runtest::testdata("tiny_aibo.yaml").string()) +
                                             " --seeds 1 --run-dir " + quoted((tmp / "x").string()));
    CHECK(no_target.code == 1);
    CHECK_THAT(no_target.err, Contains("has no budget.fitness"));
  }
}

TEST_CASE("the cart-pole on a farm of processes equals the in-process run, bit for bit", "[run][solve]") {
  ScratchDir tmp("solvefarm");
  auto stats_of = [&](const std::string& name, const std::string& how) {
    const auto dir = quoted((tmp / name).string());
    const auto r = run_isee(tmp, "run " + double_pole() + " --run-dir " + dir + " --generations 6 " + how);
    INFO(r.err);
    REQUIRE(r.code == 0);
    return runtest::generations_json(run_isee(tmp, "stats --json " + dir).out);
  };
  const auto inline_stats = stats_of("inline", "--inline --workers 1");
  CHECK(stats_of("farm", "--workers 2") == inline_stats);
  CHECK_THAT(inline_stats, Contains("\"index\": 5"));
}
