// The case runner at unit level: selection, formatting, exit status, the description rules, and
// run_cases with injected cases against a fake peer (probe after each case, unrun cases).
#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>

#include "common/app.hpp"
#include "conformance/catalog.hpp"
#include "conformance/description_check.hpp"
#include "conformance/runner.hpp"
#include "tests/conformance/fake_peer.hpp"

using namespace conformance;

namespace {

std::vector<CaseResult> sample_results() {
  return {{"hello", Level::Required, Outcome::Pass, "welcome ok", 0.01},
          {"determinism.seed", Level::Recommended, Outcome::Fail, "x differs \"at\" step 3", 0.02},
          {"error.too_many_episodes", Level::Required, Outcome::Skip, "limit too large", 0.0}};
}

}  // namespace

TEST_CASE("text output: one line per case and the summary", "[conformance][runner]") {
  const auto results = sample_results();
  CHECK(format_text(results) ==
        "PASS Required hello: welcome ok\n"
        "FAIL Recommended determinism.seed: x differs \"at\" step 3\n"
        "SKIP Required error.too_many_episodes: limit too large\n"
        "1 passed, 1 failed, 1 skipped\n");
  CHECK(format_summary({results[0]}) == "1 passed, 0 failed");
}

TEST_CASE("exit status is non-zero iff a Required case failed", "[conformance][runner]") {
  auto results = sample_results();
  CHECK(exit_status(results) == isee::kExitOk);  // a Recommended failure and a skip do not fail the run
  results.push_back({"reset", Level::Required, Outcome::Fail, "no reply", 0.0});
  CHECK(exit_status(results) == isee::kExitFailure);
  CHECK(exit_status({}) == isee::kExitOk);
}

TEST_CASE("JSON output carries counts and escaped reasons", "[conformance][runner]") {
  const auto json = format_json("tcp://h:1", sample_results());
  CHECK_THAT(json, Catch::StartsWith("{\"endpoint\": \"tcp://h:1\", \"passed\": 1, \"failed\": 1, \"skipped\": 1, "
                                     "\"required_failed\": 0, \"cases\": ["));
  CHECK_THAT(json, Catch::Contains("{\"name\": \"determinism.seed\", \"level\": \"Recommended\", \"outcome\": "
                                   "\"FAIL\", \"reason\": \"x differs \\\"at\\\" step 3\", \"seconds\": 0.02"));
  CHECK_THAT(json, Catch::EndsWith("]}\n"));
}

TEST_CASE("the catalogue: unique names, Required and Recommended, each documented", "[conformance][runner]") {
  const auto cases = all_cases();
  CHECK(cases.size() >= 25);
  std::ifstream doc(std::string(ISEE_SOURCE_DIR) + "/docs/protocols/sim-conformance.md");
  REQUIRE(doc.good());
  std::stringstream text;
  text << doc.rdbuf();
  std::set<std::string> names;
  int recommended = 0;
  for (const auto& c : cases) {
    CHECK(names.insert(c.name).second);
    CHECK_FALSE(c.description.empty());
    if (c.level == Level::Recommended) ++recommended;
    INFO("case " << c.name << " has a section in sim-conformance.md");
    CHECK(text.str().find("### `" + c.name + "` (" + level_name(c.level) + ")") != std::string::npos);
  }
  CHECK(recommended >= 3);
}

TEST_CASE("select_cases keeps catalogue order and names an unknown case", "[conformance][runner]") {
  const auto all = all_cases();
  CHECK(select_cases(all, {}).size() == all.size());
  const auto two = select_cases(all, {"close", "hello"});
  REQUIRE(two.size() == 2);
  CHECK(two[0].name == "hello");
  CHECK(two[1].name == "close");
  CHECK_THROWS_WITH(select_cases(all, {"hello", "no.such"}), Catch::Contains("unknown case 'no.such'"));
  CHECK(format_list(two) == "hello Required: " + two[0].description + "\nclose Required: " + two[1].description + "\n");
}

TEST_CASE("description rules name every problem", "[conformance][description]") {
  auto robot = conftest::valid_welcome().welcome().robot();
  CHECK(description_problems(robot).empty());
  robot.mutable_observables(0)->set_min(-INFINITY);  // unbounded observables are fine
  robot.mutable_observables(0)->set_max(INFINITY);
  CHECK(description_problems(robot).empty());

  robot.set_control_period_s(0.0);
  *robot.add_sensors() = robot.sensors(0);    // duplicate name
  robot.mutable_motors(0)->set_min_rad(0.5);  // min_rad > 0
  robot.mutable_sensors(0)->set_max(2.0);     // beyond the normalised range
  robot.mutable_observables(0)->set_unit("");
  const auto problems = description_problems(robot);
  const std::string all = [&] {
    std::string s;
    for (const auto& p : problems) s += p + "\n";
    return s;
  }();
  CHECK(problems.size() == 5);
  CHECK_THAT(all, Catch::Contains("control_period_s = 0 is not > 0"));
  CHECK_THAT(all, Catch::Contains("sensors[1] 'angle' is a duplicate name"));
  CHECK_THAT(all, Catch::Contains("motors[0] 'cmd' joint range min_rad = 0.5"));
  CHECK_THAT(all, Catch::Contains("sensors[0] 'angle' range [-1, 2] is not inside the normalised [-1, 1]"));
  CHECK_THAT(all, Catch::Contains("observables[0] 'x' has no unit"));
}

TEST_CASE("run_cases: outcomes, fresh episode ids, and a simulator that stops answering", "[conformance][runner]") {
  conftest::FakePeer peer([](const conftest::pb::Request& r) -> std::optional<conftest::pb::Reply> {
    if (r.has_hello()) return conftest::valid_welcome();
    return std::nullopt;
  });
  std::vector<std::uint64_t> ids;
  auto record_ids = [&](CaseContext& ctx) {
    ids.push_back(ctx.fresh_episode_id());
    ids.push_back(ctx.fresh_episode_id());
    (void)ctx.greeted();
    return std::string("greeted ") + ctx.welcome().robot().robot();
  };
  std::vector<Case> cases{
      {"ok", Level::Required, "passes", record_ids},
      {"second", Level::Recommended, "passes", record_ids},
      {"fails", Level::Recommended, "fails", [](CaseContext&) -> std::string { throw CaseFailure("because"); }},
      {"skips", Level::Required, "skips", [](CaseContext&) -> std::string { throw CaseSkipped("not here"); }},
      {"throws", Level::Recommended, "any exception is a failure",
       [](CaseContext&) -> std::string { throw std::runtime_error("boom"); }},
      {"silences", Level::Required, "the peer goes silent",
       [&](CaseContext&) {
         peer.set_silent(true);
         return std::string("looked fine");
       }},
      {"after", Level::Required, "never runs", record_ids},
  };
  RunOptions options{peer.endpoint(), std::chrono::milliseconds(200)};
  const auto results = run_cases(cases, options);
  REQUIRE(results.size() == cases.size());
  CHECK(results[0].outcome == Outcome::Pass);
  CHECK(results[0].reason == "greeted fake");
  CHECK(results[2].outcome == Outcome::Fail);
  CHECK(results[2].reason == "because");
  CHECK(results[3].outcome == Outcome::Skip);
  CHECK(results[4].outcome == Outcome::Fail);
  CHECK(results[4].reason == "boom");
  CHECK(results[5].outcome == Outcome::Fail);
  CHECK_THAT(results[5].reason,
             Catch::Contains("looked fine; the simulator no longer answers a Hello: no reply within"));
  CHECK(results[6].outcome == Outcome::Fail);
  CHECK(results[6].reason == "not run: the simulator stopped answering after case silences");
  CHECK(ids.size() == 4);  // the last case never ran
  CHECK(std::set<std::uint64_t>(ids.begin(), ids.end()).size() == 4);
  CHECK(exit_status(results) == isee::kExitFailure);
}
