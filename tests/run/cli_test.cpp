// `isee run / resume / stats` through the built binary on the real Aibo, kept to seconds by
// testdata/tiny_aibo.yaml (0.4 s episodes, 4 offspring per leg population, 2 generations).
#include <catch2/catch.hpp>

#include <fstream>

#include "tests/run/cli_util.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using runtest::quoted;
using runtest::run_isee;
using runtest::ScratchDir;
using runtest::testdata;

namespace {

// Checks the documented shape of `isee stats --json` with Python's json module (a strict parser).
const char* kCheckStats = R"py(
import json, sys
d = json.load(open(sys.argv[1]))
gens, seed = int(sys.argv[2]), int(sys.argv[3])
assert set(d) == {"run_id", "seed", "generations", "timing"}, sorted(d)
assert d["seed"] == seed and isinstance(d["run_id"], str)
assert [g["index"] for g in d["generations"]] == list(range(gens)), d["generations"]
keys = {"name", "size", "best", "mean", "best_system", "mean_system", "best_id", "best_hidden",
        "best_synapses", "next_size"}
for g in d["generations"]:
    assert set(g) == {"index", "populations"}, sorted(g)
    assert [p["name"] for p in g["populations"]] == ["fore_leg", "hind_leg", "cpg"], g
    for p in g["populations"]:
        assert set(p) == keys, sorted(p)
        assert p["size"] >= 1 and p["next_size"] >= 1
        for k in ("best", "mean", "best_system", "mean_system"):
            assert isinstance(p[k], float) or isinstance(p[k], int), (k, p[k])
        for k in ("size", "best_id", "best_hidden", "best_synapses", "next_size"):
            assert isinstance(p[k], int), (k, p[k])
        assert p["best"] >= p["mean"]
assert [t["index"] for t in d["timing"]] == list(range(gens))
for t in d["timing"]:
    assert set(t) == {"index", "wall_time_s", "evaluations"}, sorted(t)
    assert t["wall_time_s"] > 0 and t["evaluations"] > 0
)py";

// 0 when `json_text` passes kCheckStats.
int check_stats_json(const ScratchDir& tmp, const std::string& json_text, int generations, int seed) {
  const auto script = tmp / "check_stats.py";
  const auto data = tmp / "stats.json";
  std::ofstream(script) << kCheckStats;
  std::ofstream(data) << json_text;
  const std::string cmd = "/usr/bin/python3 " + quoted(script.string()) + " " + quoted(data.string()) + " " +
                          std::to_string(generations) + " " + std::to_string(seed) + " 1>&2";
  return std::system(cmd.c_str());
}

}  // namespace

TEST_CASE("isee run makes a run, stats reports it, resume of a finished run exits at once", "[run][cli]") {
  ScratchDir tmp("cli");
  const auto dir = (tmp / "tiny").string();
  const auto config = quoted(testdata("tiny_aibo.yaml").string());

  const auto run = run_isee(tmp, "run " + config + " --run-dir " + quoted(dir) + " --seed 11");
  INFO(run.err);
  REQUIRE(run.code == 0);
  CHECK(run.out.empty());  // progress goes to stderr
  CHECK_THAT(run.err, Contains("gen 0") && Contains("gen 1") && Contains("budget reached"));
  CHECK(std::filesystem::is_regular_file(tmp / "tiny/run.db"));

  const auto stats = run_isee(tmp, "stats --json " + quoted(dir));
  REQUIRE(stats.code == 0);
  CHECK(check_stats_json(tmp, stats.out, 2, 11) == 0);
  CHECK_THAT(stats.out, Contains("\"run_id\": \"tiny-seed11\""));

  const auto table = run_isee(tmp, "stats " + quoted(dir));
  REQUIRE(table.code == 0);
  CHECK_THAT(table.out, StartsWith("gen ") && Contains("fore_leg") && Contains("hind_leg") && Contains("cpg"));

  // The budget (2 generations) is used up: resume does nothing and says so.
  const auto resume = run_isee(tmp, "resume " + quoted(dir));
  CHECK(resume.code == 0);
  CHECK(resume.out.empty());
  CHECK_THAT(resume.err, Contains("finished"));
  CHECK(runtest::generations_json(run_isee(tmp, "stats --json " + quoted(dir)).out) ==
        runtest::generations_json(stats.out));

  // A second `isee run` into the same directory is refused and points at `isee resume`.
  const auto again = run_isee(tmp, "run " + config + " --run-dir " + quoted(dir));
  CHECK(again.code == 1);
  CHECK(again.out.empty());
  CHECK_THAT(again.err, Contains("error") && Contains("isee resume " + dir));
  CHECK(runtest::generations_json(run_isee(tmp, "stats --json " + quoted(dir)).out) ==
        runtest::generations_json(stats.out));
}

TEST_CASE("isee run with a bad experiment exits 1 naming file and line, nothing on stdout", "[run][cli][errors]") {
  ScratchDir tmp("clibad");
  const auto bad = testdata("bad_steps.yaml").string();
  const auto r = run_isee(tmp, "run " + quoted(bad) + " --run-dir " + quoted((tmp / "d").string()));
  CHECK(r.code == 1);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Contains("error") && Contains(bad + ":5:") && Contains("'evaluation.steps'"));
  // Nothing was created for the failed run.
  CHECK_FALSE(std::filesystem::exists(tmp / "d/run.db"));

  const auto missing = run_isee(tmp, "run /nonexistent/exp-abc.yaml --run-dir " + quoted((tmp / "e").string()));
  CHECK(missing.code == 1);
  CHECK(missing.out.empty());
  CHECK_THAT(missing.err, Contains("exp-abc.yaml"));
}

TEST_CASE("isee resume and stats of a directory without a run exit 1", "[run][cli][errors]") {
  ScratchDir tmp("clinorun");
  const auto dir = quoted((tmp / "none").string());
  for (const std::string& cmd : {"resume " + dir, "stats " + dir, "stats --json " + dir}) {
    INFO(cmd);
    const auto r = run_isee(tmp, cmd);
    CHECK(r.code == 1);
    CHECK(r.out.empty());
    CHECK_THAT(r.err, Contains("holds no run"));
  }
}

TEST_CASE("bad isee command lines exit 2", "[run][cli][errors]") {
  ScratchDir tmp("cliflags");
  const auto config = quoted(testdata("tiny_aibo.yaml").string());
  const auto dir = quoted((tmp / "d").string());
  for (const std::string& args : {std::string("run"),
                                  "run " + config,
                                  "run " + config + " --run-dir " + dir + " --workers 0",
                                  "run " + config + " --run-dir " + dir + " --generations 0",
                                  "run " + config + " --run-dir " + dir + " --generations many",
                                  "run " + config + " --run-dir " + dir + " --bogus",
                                  "run " + config + " --run-dir " + dir + " --in-flight 0",
                                  "run " + config + " --run-dir " + dir + " --in-flight 65",
                                  "run " + config + " --run-dir " + dir + " --in-flight 2 --inline",
                                  "run " + config + " --run-dir " + dir + " --in-flight 2",
                                  "run " + config + " --run-dir " + dir + " --simulator-processes --inline",
                                  "run " + config + " --run-dir " + dir + " --capacity 8 --inline",
                                  std::string("resume"),
                                  "resume " + dir + " --generations 0",
                                  "resume " + dir + " --in-flight 0",
                                  "resume " + dir + " --simulator-processes --in-flight 2 --inline",
                                  "resume " + dir + " --in-flight 2",
                                  std::string("stats"),
                                  std::string("frobnicate"),
                                  std::string("")}) {
    INFO("isee " << args);
    const auto r = run_isee(tmp, args);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK_FALSE(r.err.empty());
  }
  // None of them started a run.
  CHECK_FALSE(std::filesystem::exists(tmp / "d"));
}

TEST_CASE("a negative --seed is a usage error, not a wrapped-around seed", "[run][cli][errors]") {
  // CLI11 converts "-3" to an unsigned 64-bit value by wrapping (18446744073709551613).
  ScratchDir tmp("clineg");
  const auto r = run_isee(tmp, "run " + quoted(testdata("tiny_aibo.yaml").string()) + " --run-dir " +
                                   quoted((tmp / "d").string()) + " --seed -3 --generations 1");
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK_FALSE(std::filesystem::exists(tmp / "d/run.db"));
}
