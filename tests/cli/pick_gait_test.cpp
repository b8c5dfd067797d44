// scripts/pick-gait: of the best controllers of a run's generations, the fastest that passes the
// gait checks is written out; a run where none passes is an error, and so is a missing run.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "run_binary.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

const std::string kSource = ISEE_SOURCE_DIR;

std::string pick_gait(const std::string& args) {
  return "/usr/bin/python3 " + kSource + "/scripts/pick-gait " + args + " --bin " + ISEE_BIN_DIR;
}

// A run of `generations` whose only population is the frozen network `start`.
fs::path frozen_run(const fs::path& dir, const std::string& start, int generations) {
  fs::create_directories(dir);
  const fs::path yaml = dir / "exp.yaml";
  std::ofstream(yaml) << "robot: aibo\nseed: 3\nbudget: {generations: " << generations
                      << "}\nevaluation: {steps: 50}\npopulations:\n  - {name: net, start: " << start
                      << ", params: {freeze: full, target_size: 1, min_size: 1, max_size: 2, keep_best: 1}}\n"
                         "blueprint:\n  - {population: net, instance: net}\n";
  const fs::path run = dir / "run";
  const auto r = clitest::run("isee", "run " + yaml.string() + " --run-dir " + run.string() + " --inline");
  REQUIRE(r.code == 0);
  return run;
}

}  // namespace

TEST_CASE("pick-gait writes the fastest passing generation's best", "[cli][pick-gait]") {
  const fs::path dir = fs::temp_directory_path() / ("isee-pick-gait-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const fs::path run = frozen_run(dir, kSource + "/examples/gaits/cpg-trot.json", 2);
  const fs::path out = dir / "gait.json";
  const auto r = clitest::run_command(pick_gait(run.string() + " --out " + out.string() + " --every 1 --runs 2"));
  INFO(r.out << r.err);
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("gen     0:") && Contains("gen     1:") && Contains("gait ok"));
  CHECK_THAT(r.out, Contains("picked generation 0"));  // equal speeds: the first wins
  // The pick is the hand-designed trot itself, assembled (same neurons and synapses).
  const auto speed = clitest::run("isee", "speed --net " + out.string() + " --runs 2 --json");
  const auto reference =
      clitest::run("isee", "speed --net " + kSource + "/examples/gaits/cpg-trot.json --runs 2 --json");
  REQUIRE(speed.code == 0);
  CHECK(speed.out.substr(speed.out.find("\"runs\"")) == reference.out.substr(reference.out.find("\"runs\"")));
  // The trot drifts about 1.4 deg/m: demanding less, nothing is straight enough.
  const auto strict = clitest::run_command(
      pick_gait(run.string() + " --out " + (dir / "x.json").string() + " --every 1 --runs 2 --max-drift 0.1"));
  CHECK(strict.code != 0);
  CHECK_THAT(strict.out, Contains("(not straight)") && Contains("gait ok"));
  CHECK_THAT(strict.err, Contains("walks straight"));
  fs::remove_all(dir);
}

TEST_CASE("pick-gait: no passing generation, no run, bad flags are errors", "[cli][pick-gait]") {
  const fs::path dir = fs::temp_directory_path() / ("isee-pick-gait-bad-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // The bare CPG drives no motor: the robot stands, which is no gait.
  const fs::path run = frozen_run(dir, kSource + "/experiments/networks/cpg-so2.json", 1);
  const fs::path out = dir / "gait.json";
  auto r = clitest::run_command(pick_gait(run.string() + " --out " + out.string() + " --every 1 --runs 1"));
  CHECK(r.code != 0);
  CHECK_THAT(r.out, Contains("gait FAIL"));
  CHECK_THAT(r.err, Contains("no generation passes the gait checks"));
  CHECK_FALSE(fs::exists(out));
  r = clitest::run_command(pick_gait((dir / "missing").string() + " --out " + out.string()));
  CHECK(r.code != 0);
  CHECK_THAT(r.err, Contains("missing") && Contains("no run"));
  r = clitest::run_command(pick_gait(run.string() + " --out " + out.string() + " --every 0"));
  CHECK(r.code != 0);
  CHECK_THAT(r.err, Contains("--every"));
  fs::remove_all(dir);
}
