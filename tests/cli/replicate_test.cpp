// isee replicate: one run per seed, measured as a paper reports it. An experiment whose one
// population is the shipped gait, frozen, makes the measurement checkable: its first gait is
// generation 0 and the best gait's course speeds are exactly those docs/results.md reports for
// examples/gaits/evolved.json.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/run_binary.hpp"

using clitest::run;

namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::path("/tmp") / ("isee-replicate-" + std::to_string(::getpid()));
  Scratch() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch() { fs::remove_all(dir); }
};

std::string fixed_gait_experiment(const fs::path& dir, unsigned steps = 100) {
  const auto path = dir / "fixed.yaml";
  std::ofstream(path) << "robot: aibo\nseed: 1\nbudget: {generations: 2}\nevaluation:\n  steps: " << steps
                      << "\n  fitness:\n    - {kind: signed_square_sum, channel: x, weight: 1}\n"
                         "  sensor_noise: 0.01\n  contact_sensors: false\npopulations:\n  - name: controller\n"
                         "    start: "
                      << ISEE_SOURCE_DIR
                      << "/examples/gaits/evolved.json\n"
                         "    params: {freeze: full, target_size: 1, min_size: 1, max_size: 2, keep_best: 1}\n";
  return path.string();
}

}  // namespace

TEST_CASE("isee replicate runs every seed and measures the best gait as isee speed does", "[cli][replicate]") {
  Scratch s;
  const auto experiment = fixed_gait_experiment(s.dir);
  const std::string args =
      "replicate " + experiment + " --seeds 1,2 --run-dir " + (s.dir / "runs").string() + " --every 1 --threads 1";
  const auto o = run("isee", args + " --json");
  REQUIRE(o.code == 0);
  const auto j = nlohmann::json::parse(o.out);
  REQUIRE(j["seeds"].size() == 2);
  for (const auto& seed : j["seeds"]) {
    CHECK(seed["generations"] == 2);
    CHECK(seed["first_gait"]["generation"] == 0);
    const auto& best = seed["best"];
    // docs/results.md: 43.72 cm/s nominal, 42.80 randomised (10 runs), 48 neurons / 154 synapses.
    CHECK(best["nominal"]["mean_cm_s"].get<double>() == Approx(43.72).margin(0.005));
    CHECK(best["randomised"]["mean_cm_s"].get<double>() == Approx(42.80).margin(0.005));
    CHECK(best["size"]["thesis_neurons"] == 48);
    CHECK(best["size"]["synapses"] == 154);
    CHECK(seed["sampled"].size() == 2);
  }
  CHECK(j["summary"]["best_nominal_cm_s"]["n"] == 2);
  CHECK(j["summary"]["best_nominal_cm_s"]["median"].get<double>() == Approx(43.72).margin(0.005));
  CHECK(j["summary"]["first_gait_evaluations"]["n"] == 2);
  // Every seed has a gait: the median over all seeds is the plain one.
  CHECK(j["summary"]["first_gait_evaluations_all_seeds"] == j["summary"]["first_gait_evaluations"]["median"]);
  CHECK(j["summary"]["first_gait_wall_s_all_seeds"] == j["summary"]["first_gait_wall_s"]["median"]);
  CHECK(fs::exists(s.dir / "runs/seed-1/run.db"));
  CHECK(fs::exists(s.dir / "runs/seed-2/run.db"));

  // Again: the finished runs are not run again (nor even resumed: their files stay as they are),
  // and the measurement is the same.
  const auto db_before = clitest::slurp((s.dir / "runs/seed-1/run.db").string());
  const auto again = run("isee", args + " --json");
  CHECK(clitest::slurp((s.dir / "runs/seed-1/run.db").string()) == db_before);
  REQUIRE(again.code == 0);
  CHECK(nlohmann::json::parse(again.out)["seeds"] == j["seeds"]);
  // At an equal, smaller budget: only the first generation counts.
  const auto shorter = run("isee", args + " --no-run --generations 1 --json");
  REQUIRE(shorter.code == 0);
  const auto first_only = nlohmann::json::parse(shorter.out)["seeds"][0];
  CHECK(first_only["generations"] == 1);
  CHECK(first_only["sampled"].size() == 1);
  // The text table names every seed and the summary.
  const auto text = run("isee", args + " --no-run");
  REQUIRE(text.code == 0);
  CHECK_THAT(text.out, Catch::Contains("median (range) over 2 seeds") && Catch::Contains("43.7"));
  // The size line counts the seeds with a gait once, at its end (here: all, so not at all).
  CHECK_THAT(text.out, Catch::Contains("48 (48 to 48) neurons, 154 (154 to 154) synapses\n"));
  CHECK_THAT(text.out, !Catch::Contains("over all 2 seeds"));
  // No seed with a gait: no median over all seeds either (null), and the table says none.
  const auto strict = run("isee", args + " --no-run --min-speed 1000 --json");
  REQUIRE(strict.code == 0);
  const auto none = nlohmann::json::parse(strict.out)["summary"];
  CHECK(none["first_gait_wall_s"]["n"] == 0);
  CHECK(none["first_gait_wall_s_all_seeds"].is_null());
  CHECK(none["first_gait_evaluations_all_seeds"].is_null());
}

TEST_CASE("isee replicate refuses a run directory of another experiment and bad flags", "[cli][replicate][errors]") {
  Scratch s;
  const auto experiment = fixed_gait_experiment(s.dir);
  const auto runs = (s.dir / "runs").string();
  REQUIRE(run("isee", "replicate " + experiment + " --seeds 1 --run-dir " + runs + " --every 1").code == 0);
  // The same directory for an experiment that differs (episode length): refused, nothing run.
  const fs::path other_dir = s.dir / "other";
  fs::create_directories(other_dir);
  const auto other = fixed_gait_experiment(other_dir, 200);
  auto o = run("isee", "replicate " + other + " --seeds 1 --run-dir " + runs);
  CHECK(o.code == 1);
  CHECK_THAT(o.err, Catch::Contains("holds a run of another experiment"));
  o = run("isee", "replicate " + experiment + " --seeds 3 --run-dir " + runs + " --no-run");
  CHECK(o.code == 1);
  CHECK_THAT(o.err, Catch::Contains("no run of seed 3"));
  o = run("isee", "replicate " + experiment + " --seeds x --run-dir " + runs);
  CHECK(o.code != 0);
  CHECK_THAT(o.err, Catch::Contains("--seeds"));
}
