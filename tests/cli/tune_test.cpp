// isee tune: CMA-ES finds the working window of a hand-built gait's parameter through the same
// course code as isee speed; a search is a function of its seed and resumes bit-identically; bad
// flags and directories are named.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_binary.hpp"

using Catch::Matchers::Contains;
using clitest::run;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

const std::string kTrot = std::string(ISEE_SOURCE_DIR) + "/examples/gaits/cpg-trot.json";
const std::string kKnees = "b:6+b:9+b:12+b:15";  // the knee bias of all four legs (docs/analysis.md, isee sweep)

struct Scratch {
  fs::path dir = fs::temp_directory_path() / ("isee-tune-" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
  std::string operator/(const std::string& name) const { return (dir / name).string(); }
};

// The trot with its knees biased to `bias`; it walks in a narrow window (0.19 ... 0.22 at seed 1,
// isee sweep), and not at 0.17.
std::string trot_with_knees(const Scratch& s, double bias) {
  auto j = json::parse(clitest::slurp(kTrot));
  for (auto& n : j["neurons"])
    if (n["id"] == 6 || n["id"] == 9 || n["id"] == 12 || n["id"] == 15) n["bias"] = bias;
  const auto path = s / "trot-knees.json";
  std::ofstream(path) << j.dump(2);
  return path;
}

json outcome_of(const std::string& dir) {  // the search without pagmo's archive (see tests/tune)
  auto state = json::parse(clitest::slurp(dir + "/state.json"));
  auto search = json::parse(state["search"].get<std::string>());
  search.erase("cmaes");
  for (auto& h : state["history"]) h.erase("wall_s");
  return {{"search", search}, {"history", state["history"]}};
}

const std::string kQuick = " --runs 1 --final-runs 1 --mass 0 --strength 0 --friction 0 --no-gait-check";

}  // namespace

TEST_CASE("isee tune: CMA-ES finds where the trot walks from a knee bias where it does not", "[cli][tune]") {
  Scratch s;
  const auto net = trot_with_knees(s, 0.17);
  const auto o = run("isee", "tune --net " + net + " --param " + kKnees + "=0.15:0.25 --budget 36 --seed 2" + kQuick +
                                 " --run-dir " + (s / "run") + " --out " + (s / "tuned.json"));
  INFO(o.err);
  REQUIRE(o.code == 0);
  CHECK_THAT(o.err, Contains("gen 1 |") && Contains("budget reached"));
  const auto r = json::parse(clitest::slurp(s / "run/result.json"));
  CHECK(r["params"][0]["from"] == Approx(0.17));
  const double to = r["params"][0]["to"];
  // The window moves a little with the runs' sensor noise (at seed 1: 0.19 ... 0.22).
  CHECK(to > 0.175);
  CHECK(to < 0.225);
  CHECK(r["nominal_cm_s"]["from"].get<double>() < 5);
  CHECK(r["nominal_cm_s"]["to"].get<double>() > 30);
  CHECK(r["evaluations"].get<int>() <= 36);
  // The tuned network says what was tuned, from what and by how much.
  const auto tuned = json::parse(clitest::slurp(s / "tuned.json"));
  CHECK_THAT(tuned.dump(), Contains("tune.params") && Contains(kKnees + " 0.17 ->") && Contains("tune.speed"));
  for (const auto& n : tuned["neurons"])
    if (n["id"] == 6) CHECK(n["bias"].get<double>() == Approx(to));
}

TEST_CASE("isee tune: the same seed gives the same search, and a resumed search is the same search", "[cli][tune]") {
  Scratch s;
  const auto net = trot_with_knees(s, 0.2);
  const std::string base = "tune --net " + net + " --param " + kKnees + "=0.15:0.25 --seed 5" + kQuick;
  auto a = run("isee", base + " --budget 21 --run-dir " + (s / "a") + " --out " + (s / "a.json"));
  REQUIRE(a.code == 0);
  auto b = run("isee", base + " --budget 11 --run-dir " + (s / "b") + " --out " + (s / "b.json"));
  REQUIRE(b.code == 0);
  b = run("isee", "tune --resume " + (s / "b") + " --budget 21");
  INFO(b.err);
  REQUIRE(b.code == 0);
  CHECK_THAT(b.err, Contains("resuming"));
  // The extended budget is recorded: a later resume keeps it.
  CHECK(json::parse(clitest::slurp(s / "b/tune.json"))["budget"] == 21);
  // A resume takes the search's settings from its directory; a flag that would change them is refused.
  const auto changed = run("isee", "tune --resume " + (s / "b") + " --runs 3");
  CHECK(changed.code != 0);
  CHECK_THAT(changed.err, Contains("--resume") && Contains("--runs"));
  CHECK(outcome_of(s / "a") == outcome_of(s / "b"));
  const auto ra = json::parse(clitest::slurp(s / "a/result.json")),
             rb = json::parse(clitest::slurp(s / "b/result.json"));
  CHECK(ra["params"] == rb["params"]);
  CHECK(ra["nominal_cm_s"] == rb["nominal_cm_s"]);
  auto c = run("isee", "tune --net " + net + " --param " + kKnees + "=0.15:0.25 --seed 6" + kQuick +
                           " --budget 21 --run-dir " + (s / "c") + " --out " + (s / "c.json"));
  REQUIRE(c.code == 0);
  CHECK(outcome_of(s / "c") != outcome_of(s / "a"));
}

TEST_CASE("isee tune: bad parameters, bounds and directories are named", "[cli][tune][errors]") {
  Scratch s;
  const std::string base = "tune --net " + kTrot + kQuick + " --budget 6 --out " + (s / "t.json") + " --run-dir ";
  auto o = run("isee", base + (s / "x") + " --param b:999");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("--param") && Contains("no neuron 999"));
  o = run("isee", base + (s / "x") + " --param " + kKnees + "=0.3");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("bounds are LO:HI"));
  o = run("isee", base + (s / "x") + " --param " + kKnees + "=0.3:0.5");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("is outside the bounds"));
  o = run("isee", base + (s / "x") + " --param " + kKnees + "=0.25:0.15");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("lower bound must be below"));
  CHECK_FALSE(fs::exists(s / "x"));  // nothing written for a refused search
  o = run("isee", "tune --resume " + (s / "nothing"));
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("holds no tuning"));
  o = run("isee", "tune --net " + kTrot);
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("needs --net, --param, --run-dir and --out"));
  REQUIRE(run("isee", base + (s / "y") + " --param " + kKnees + "=0.15:0.25").code == 0);
  o = run("isee", base + (s / "y") + " --param " + kKnees + "=0.15:0.25");
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Contains("holds a tuning already") && Contains("--resume"));
}

TEST_CASE("isee tune --workers: on a farm of worker processes the search is the one in process, bit for bit",
          "[cli][tune][farm]") {
  Scratch s;
  const auto net = trot_with_knees(s, 0.2);
  const std::string base = "tune --net " + net + " --param " + kKnees + "=0.15:0.25 --seed 5 --runs 2" +
                           " --final-runs 1 --mass 0.1 --strength 0 --friction 0 --no-gait-check";
  const auto local = run("isee", base + " --budget 16 --run-dir " + (s / "local") + " --out " + (s / "l.json"));
  REQUIRE(local.code == 0);
  const auto farm =
      run("isee", base + " --budget 11 --workers 2 --run-dir " + (s / "farm") + " --out " + (s / "f.json"));
  INFO(farm.err);
  REQUIRE(farm.code == 0);
  CHECK_THAT(farm.err, Contains("on the farm at") && Contains("2 local worker(s)"));
  // Resumed with another number of workers, to the same budget.
  const auto resumed = run("isee", "tune --resume " + (s / "farm") + " --budget 16 --workers 1");
  INFO(resumed.err);
  REQUIRE(resumed.code == 0);
  CHECK(outcome_of(s / "local") == outcome_of(s / "farm"));
  const auto rl = json::parse(clitest::slurp(s / "local/result.json")),
             rf = json::parse(clitest::slurp(s / "farm/result.json"));
  CHECK(rl["params"] == rf["params"]);
  CHECK(rl["finalists"] == rf["finalists"]);
}
