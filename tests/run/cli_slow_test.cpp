// Determinism through the CLI on the real Aibo: a run stopped by its budget and resumed with a
// larger one equals a run that went straight through, and the worker count changes nothing.
#include <catch2/catch.hpp>

#include <csignal>
#include <cstdlib>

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

TEST_CASE("isee resume with another worker count, in process after a farm start and the other way round",
          "[run][cli][slow]") {
  ScratchDir tmp("cliresume");
  const auto config = quoted(runtest::testdata("tiny_aibo.yaml").string());
  auto stats_of = [&](const std::string& name) {
    const auto r = run_isee(tmp, "stats --json " + quoted((tmp / name).string()));
    REQUIRE(r.code == 0);
    return generations_json(r.out);
  };
  auto ok = [&](const std::string& args) {
    const auto r = run_isee(tmp, args);
    INFO(args << "\n" << r.err);
    REQUIRE(r.code == 0);
  };
  auto dir = [&](const std::string& name) { return quoted((tmp / name).string()); };
  ok("run " + config + " --run-dir " + dir("straight") + " --generations 4 --workers 2");
  // Started on a farm of 2, resumed in process with 1 thread, then on a farm of 1.
  ok("run " + config + " --run-dir " + dir("farm-first") + " --workers 2");  // budget: 2 generations
  ok("resume " + dir("farm-first") + " --inline --workers 1 --generations 3");
  ok("resume " + dir("farm-first") + " --workers 1 --generations 4");
  // Started in process, resumed on a farm of 2.
  ok("run " + config + " --run-dir " + dir("inline-first") + " --inline --workers 1");
  ok("resume " + dir("inline-first") + " --workers 2 --generations 4");
  const auto reference = stats_of("straight");
  CHECK(reference.find("\"index\": 3") != std::string::npos);
  CHECK(stats_of("farm-first") == reference);
  CHECK(stats_of("inline-first") == reference);
  const auto bad = run_isee(tmp, "resume " + dir("straight") + " --workers 0");
  CHECK(bad.code != 0);
}

TEST_CASE("a run killed inside the transaction that saves a generation resumes bit-identically", "[run][cli][slow]") {
  ScratchDir tmp("clikill");
  const auto config = quoted(runtest::testdata("tiny_aibo.yaml").string());
  auto dir = [&](const std::string& name) { return quoted((tmp / name).string()); };
  auto stats_of = [&](const std::string& name) {
    const auto r = run_isee(tmp, "stats --json " + dir(name));
    REQUIRE(r.code == 0);
    return generations_json(r.out);
  };
  REQUIRE(run_isee(tmp, "run " + config + " --run-dir " + dir("straight") + " --inline --generations 3").code == 0);
  // The test-only fault point (evosun/store/run_store.cpp): SIGKILL after generation 1's rows are
  // written, before its commit.
  ::setenv("ISEE_FAULT_KILL_IN_COMMIT", "1", 1);
  const auto killed = run_isee(tmp, "run " + config + " --run-dir " + dir("killed") + " --inline --generations 3");
  ::unsetenv("ISEE_FAULT_KILL_IN_COMMIT");
  CHECK(killed.code == 128 + SIGKILL);
  const auto after_kill = stats_of("killed");
  CHECK(after_kill.find("\"index\": 0") != std::string::npos);
  CHECK(after_kill.find("\"index\": 1") == std::string::npos);  // rolled back, not half there
  const auto resumed = run_isee(tmp, "resume " + dir("killed"));
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK(stats_of("killed") == stats_of("straight"));
}
