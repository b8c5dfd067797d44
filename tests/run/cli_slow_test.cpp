// Determinism through the CLI on the real Aibo: a run stopped by its budget and resumed with a
// larger one equals a run that went straight through, and the worker count changes nothing.
#include <catch2/catch.hpp>

#include "tests/run/cli_util.hpp"

using runtest::generations_json;
using runtest::quoted;
using runtest::run_isee;
using runtest::ScratchDir;

TEST_CASE("isee run 2 generations + resume --generations 3 equals a 3-generation run, for 1 and 2 workers",
          "[run][cli][slow]") {
  ScratchDir tmp("clidet");
  const auto config = quoted(runtest::testdata("tiny_aibo.yaml").string());
  auto stats_of = [&](const std::string& name) {
    const auto r = run_isee(tmp, "stats --json " + quoted((tmp / name).string()));
    REQUIRE(r.code == 0);
    return generations_json(r.out);
  };
  auto run = [&](const std::string& name, const std::string& flags) {
    const auto r = run_isee(tmp, "run " + config + " --run-dir " + quoted((tmp / name).string()) + " " + flags);
    INFO(r.err);
    REQUIRE(r.code == 0);
  };

  run("straight2", "--generations 3 --workers 2");
  run("straight1", "--generations 3 --workers 1");
  run("split", "--workers 2");  // the experiment's budget: 2 generations
  const auto two = stats_of("split");
  const auto resumed = run_isee(tmp, "resume " + quoted((tmp / "split").string()) + " --generations 3");
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK(resumed.out.empty());

  const auto reference = stats_of("straight2");
  CHECK(reference.find("\"index\": 2") != std::string::npos);
  CHECK(reference.find("\"index\": 3") == std::string::npos);
  CHECK(stats_of("straight1") == reference);
  CHECK(stats_of("split") == reference);
  // The first two generations of the split run were already the straight run's ("], " cut off).
  CHECK(reference.rfind(two.substr(0, two.size() - 3), 0) == 0);
  // The resumed run is finished at its new budget.
  const auto again = run_isee(tmp, "resume " + quoted((tmp / "split").string()));
  CHECK(again.code == 0);
  CHECK(stats_of("split") == reference);
}
