// Experiment files: the demo and a minimal file load as written; every kind of bad input is an
// isee::InputError naming the origin, the line and the key path.
#include <catch2/catch.hpp>

#include "common/app.hpp"
#include "evosun/config/experiment.hpp"
#include "hinton/io/net_json.hpp"
#include "tests/run/run_fixture.hpp"

using Catch::Matchers::Contains;
using evosun::Experiment;
using evosun::parse_experiment;
using runtest::testdata;

namespace {

// A valid population block (lines 1-3); each error case appends its bad lines from line 4 on.
const std::string kPopulations =
    "populations:\n"
    "  - name: solo\n"
    "    empty: {outputs: [v.cmd]}\n";

Experiment parse(const std::string& text, bool load_networks = true) {
  return parse_experiment(text, "mem.yaml", std::string(ISEE_TESTDATA_DIR), load_networks);
}

// The message of the InputError that `text` must raise.
std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const isee::InputError& e) {
    return e.what();
  }
  FAIL("no InputError for:\n" << text);
  return {};
}

// "mem.yaml:<line>:" - the error points at the offending line.
std::string at_line(int line) { return "mem.yaml:" + std::to_string(line) + ":"; }

std::filesystem::path demo_path() { return std::filesystem::path(ISEE_SOURCE_DIR) / "experiments/demo.yaml"; }

}  // namespace

TEST_CASE("experiments/demo.yaml loads as written", "[run][config]") {
  const Experiment e = evosun::load_experiment(demo_path());
  CHECK(e.robot == "aibo");
  CHECK(e.seed == 1);
  CHECK(e.workers == 2);
  CHECK(e.budget == evosun::Budget{30, std::nullopt, std::nullopt});
  CHECK(e.evolution.pairing == evosun::PairingPolicy::Best);
  CHECK(e.evolution.trials == 1);
  CHECK(e.evolution.seeding == evosun::TrialSeeding::Shared);
  CHECK(e.evaluation.combine == hinton::Combine::Mean);

  const auto& s = e.evaluation;
  CHECK(s.steps == 500);
  CHECK(s.warmup_steps == 0);
  CHECK(s.net_updates_per_tick == 1);
  REQUIRE(s.terms.size() == 1);
  CHECK(s.terms[0] == hinton::FitnessTerm{hinton::TermKind::SignedSquareSum, "x", 1.0, "", 0.0});
  hinton::SimSettings sim;
  sim.sensor_noise = 0.01;
  CHECK(s.sim == sim);

  const auto leg =
      hinton::load_net_file(std::filesystem::path(ISEE_SOURCE_DIR) / "experiments/networks/leg-empty.json");
  const auto cpg = hinton::load_net_file(std::filesystem::path(ISEE_SOURCE_DIR) / "experiments/networks/cpg-so2.json");
  const auto& pops = e.evolution.populations;
  REQUIRE(pops.size() == 3);
  CHECK(pops[0].name == "fore_leg");
  CHECK(pops[1].name == "hind_leg");
  CHECK(pops[2].name == "cpg");
  REQUIRE(pops[0].start.size() == 1);
  CHECK(pops[0].start[0] == leg);
  CHECK(pops[1].start == std::vector<evosun::Genome>{leg});
  CHECK(pops[2].start == std::vector<evosun::Genome>{cpg});

  auto legs = evosun::default_ens3_params();
  legs.target_size = 16;
  legs.min_size = 4;
  legs.max_size = 48;
  legs.cost_neuron = 0;
  legs.cost_synapse = 0;
  legs.p_insert_neuron = 0.05;
  legs.p_insert_synapse = 0.1;
  legs.p_delete_neuron = 0.1;
  legs.p_delete_synapse = 0.1;
  legs.p_weight = 0.5;
  legs.sigma_weight = 0.5;
  legs.max_hidden = 6;
  CHECK(pops[0].params == legs);
  CHECK(pops[1].params == legs);
  auto frozen = evosun::default_ens3_params();
  frozen.freeze = evosun::Freeze::Full;
  frozen.target_size = 1;
  frozen.min_size = 1;
  frozen.max_size = 2;
  frozen.keep_best = 1;
  CHECK(pops[2].params == frozen);

  const evosun::Blueprint bp{{{"fore_leg", "rf", {{"leg", "rf"}}},
                              {"fore_leg", "lf", {{"leg", "lf"}}},
                              {"hind_leg", "rh", {{"leg", "rh"}}},
                              {"hind_leg", "lh", {{"leg", "lh"}}},
                              {"cpg", "cpg", {}}}};
  CHECK(e.evolution.blueprint == bp);
  // The demo is a valid run configuration.
  CHECK(evosun::config_errors(e.evolution).empty());
}

TEST_CASE("without loading networks (resume) the populations keep empty start lists", "[run][config]") {
  const auto text = runtest::read_file(demo_path());
  const Experiment e = parse_experiment(text, "demo (recorded)", "/nonexistent", false);
  REQUIRE(e.evolution.populations.size() == 3);
  for (const auto& p : e.evolution.populations) CHECK(p.start.empty());
  CHECK(e.evolution.populations[0].params.target_size == 16);
  CHECK(e.evaluation.steps == 500);
  CHECK(e.evolution.blueprint.instances.size() == 5);
}

TEST_CASE("a minimal experiment gets every default", "[run][config]") {
  const Experiment e = evosun::load_experiment(testdata("minimal.yaml"));
  const Experiment defaults;
  CHECK(e.robot == "aibo");
  CHECK(e.seed == defaults.seed);
  CHECK(e.workers == defaults.workers);
  CHECK(e.budget == evosun::Budget{});
  CHECK(e.evaluation == hinton::EvalSpec{});
  CHECK(e.evaluation.combine == hinton::Combine::Mean);
  CHECK(e.evolution.pairing == evosun::PairingPolicy::Best);
  CHECK(e.evolution.trials == 1);
  CHECK(e.evolution.seeding == evosun::TrialSeeding::Shared);
  CHECK(e.evolution.blueprint.instances.empty());
  REQUIRE(e.evolution.populations.size() == 1);
  const auto& p = e.evolution.populations[0];
  CHECK(p.name == "solo");
  CHECK(p.params == evosun::default_ens3_params());
  evosun::Genome empty;
  empty.neurons.push_back({0, hinton::Role::Output, 0.0, "v.cmd", ""});
  CHECK(p.start == std::vector<evosun::Genome>{empty});
}

TEST_CASE("the FakeSim test experiment loads every section", "[run][config]") {
  const Experiment e = runtest::fake_experiment();
  CHECK(e.robot == "point");
  CHECK(e.evolution.trials == 2);
  CHECK(e.evolution.seeding == evosun::TrialSeeding::PerGroup);
  REQUIRE(e.evaluation.terms.size() == 2);
  CHECK(e.evaluation.terms[1] ==
        hinton::FitnessTerm{hinton::TermKind::DirectionChanges, "v.cmd", -0.5, "wiggle", 0.01});
  CHECK(e.evaluation.warmup_steps == 2);
  const auto& drive = e.evolution.populations.at(0).start.at(0);
  REQUIRE(drive.neurons.size() == 3);
  CHECK(drive.neurons[0].name == "x.sense");
  CHECK(drive.neurons[1].name == "@osc");
  CHECK(drive.neurons[1].role == hinton::Role::Input);
  CHECK(drive.neurons[2].role == hinton::Role::Output);
  CHECK(e.evolution.populations.at(1).params.freeze == evosun::Freeze::Structure);
  CHECK(e.evolution.blueprint.instances.at(1).substitutions == std::map<std::string, std::string>{{"m", "unused"}});
}

TEST_CASE("sim settings: environment, randomization and sensors are read as written", "[run][config]") {
  const Experiment e = parse(kPopulations +
                             "evaluation:\n"
                             "  steps: 100\n"
                             "  warmup_steps: 10\n"
                             "  combine: sum\n"
                             "  net_updates_per_tick: 3\n"
                             "  contact_sensors: false\n"
                             "  substeps: 4\n"
                             "  fall: {min_height_m: 0.12, max_tilt_rad: 0.5}\n"
                             "  environment: {terrain: barriers, barrier_height_m: 0.02, barrier_depth_m: 0.1,\n"
                             "                barrier_spacing_m: 0.5, barrier_count: 7, barrier_first_x_m: -0.25}\n"
                             "  randomization: {body_mass: 0.1, motor_strength: 0.2, ground_friction: 0.3,\n"
                             "                  start_position_m: 0.05, start_yaw_rad: 0.5, start_joint_rad: 0.1}\n"
                             "budget: {generations: 3, evaluations: 1000, time_s: 2.5, fitness: 1e5}\n"
                             "pairing: index\n");
  hinton::SimSettings s;
  s.terrain = hinton::SimSettings::Terrain::Barriers;
  s.barrier_height_m = 0.02;
  s.barrier_depth_m = 0.1;
  s.barrier_spacing_m = 0.5;
  s.barrier_count = 7;
  s.barrier_first_x_m = -0.25;
  s.rand_body_mass = 0.1;
  s.rand_motor_strength = 0.2;
  s.rand_ground_friction = 0.3;
  s.rand_start_position_m = 0.05;
  s.rand_start_yaw_rad = 0.5;
  s.rand_start_joint_rad = 0.1;
  s.contact_sensors = false;
  s.substeps = 4;
  s.fall_min_height_m = 0.12;
  s.fall_max_tilt_rad = 0.5;
  CHECK(e.evaluation.sim == s);
  CHECK(e.evaluation.steps == 100);
  CHECK(e.evaluation.warmup_steps == 10);
  CHECK(e.evaluation.net_updates_per_tick == 3);
  CHECK(e.evaluation.combine == hinton::Combine::Sum);
  CHECK(e.budget == evosun::Budget{3, 1000, 2.5, 1e5});
  CHECK(e.evolution.pairing == evosun::PairingPolicy::Index);
}

TEST_CASE("unknown keys are errors naming the key path and line", "[run][config][errors]") {
  SECTION("top level") {
    const auto m = error_of(kPopulations + "robots: aibo\n");
    CHECK_THAT(m, Contains(at_line(4)) && Contains("'robots'") && Contains("unknown key"));
    CHECK_THAT(m, Contains("allowed: robot, seed"));
  }
  SECTION("nested in a list") {
    const auto m = error_of(kPopulations +
                            "evaluation:\n"
                            "  fitness:\n"
                            "    - {kind: sum, channel: x}\n"
                            "    - {kind: final, channel: x, wieght: 2}\n");
    CHECK_THAT(m, Contains(at_line(7)) && Contains("'evaluation.fitness[1].wieght'") && Contains("unknown key"));
  }
  SECTION("in a population's params") {
    const auto m = error_of(kPopulations + "    params: {p_biass: 0.1}\n");
    CHECK_THAT(m, Contains(at_line(4)) && Contains("'populations[0].params.p_biass'"));
  }
}

TEST_CASE("wrong types are errors naming the key path and line", "[run][config][errors]") {
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  steps: many\n"),
             Contains(at_line(5)) && Contains("'evaluation.steps'") && Contains("'many' is not a whole number"));
  CHECK_THAT(error_of(kPopulations + "seed: 1.5\n"), Contains(at_line(4)) && Contains("'seed'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  sensor_noise: loud\n"),
             Contains(at_line(5)) && Contains("'evaluation.sensor_noise'") && Contains("is not a number"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  contact_sensors: maybe\n"),
             Contains(at_line(5)) && Contains("'evaluation.contact_sensors'") && Contains("true or false"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fall: {min_height_m: -1}\n"),
             Contains(at_line(5)) && Contains("'evaluation.fall.min_height_m'") && Contains("[0, 10]"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fall: {max_tilt_rad: 0}\n"),
             Contains("'evaluation.fall.max_tilt_rad'") && Contains("(0, pi]"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fall: {height: 1}\n"), Contains("'evaluation.fall.height'"));
  CHECK_THAT(error_of(kPopulations + "evaluation: 5\n"),
             Contains(at_line(4)) && Contains("'evaluation': must be a mapping"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fitness: {kind: sum}\n"),
             Contains(at_line(5)) && Contains("'evaluation.fitness'") && Contains("list"));
  CHECK_THAT(error_of(kPopulations + "robot: [a, b]\n"), Contains(at_line(4)) && Contains("'robot'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fitness:\n    - {kind: sum, channel: x, weight: .nan}\n"),
             Contains(at_line(6)) && Contains("'evaluation.fitness[0].weight'") && Contains("finite"));
}

TEST_CASE("out-of-range and negative values are errors naming the key path and line", "[run][config][errors]") {
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  sensor_noise: 2\n"),
             Contains(at_line(5)) && Contains("'evaluation.sensor_noise'") && Contains("[0, 1]"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  steps: -5\n"),
             Contains(at_line(5)) && Contains("'evaluation.steps'") && Contains("must not be negative"));
  CHECK_THAT(error_of(kPopulations + "seed: -1\n"), Contains(at_line(4)) && Contains("'seed'") && Contains("negative"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  steps: 0\n"),
             Contains(at_line(5)) && Contains("'evaluation.steps'") && Contains("outside"));
  CHECK_THAT(error_of(kPopulations + "workers: 0\n"), Contains(at_line(4)) && Contains("'workers'"));
  CHECK_THAT(error_of(kPopulations + "budget: {time_s: 0}\n"), Contains(at_line(4)) && Contains("'budget.time_s'"));
  CHECK_THAT(error_of(kPopulations + "budget: {fitness: many}\n"),
             Contains(at_line(4)) && Contains("'budget.fitness'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  environment: {barrier_height_m: 3}\n"),
             Contains(at_line(5)) && Contains("'evaluation.environment.barrier_height_m'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  randomization: {body_mass: 0.95}\n"),
             Contains(at_line(5)) && Contains("'evaluation.randomization.body_mass'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  trials: 0\n"),
             Contains(at_line(5)) && Contains("'evaluation.trials'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  steps: 99999999999999999999\n"),
             Contains(at_line(5)) && Contains("'evaluation.steps'"));
}

TEST_CASE("unknown enum names are errors naming the key path and line", "[run][config][errors]") {
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  environment: {terrain: hills}\n"),
             Contains(at_line(5)) && Contains("'evaluation.environment.terrain'") && Contains("'hills'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fitness:\n    - {kind: foo, channel: x}\n"),
             Contains(at_line(6)) && Contains("'evaluation.fitness[0].kind'") && Contains("'foo' is not one of"));
  CHECK_THAT(error_of(kPopulations + "pairing: worst\n"),
             Contains(at_line(4)) && Contains("'pairing'") && Contains("'worst' is not best, alternating or index"));
  CHECK_THAT(error_of(kPopulations + "    params: {freeze: maybe}\n"),
             Contains(at_line(4)) && Contains("'populations[0].params.freeze'") && Contains("'maybe'"));
  CHECK_THAT(error_of(kPopulations + "    params: {port_wiring: closed}\n"),
             Contains(at_line(4)) && Contains("'populations[0].params.port_wiring'") &&
                 Contains("'closed' is not open or interneuron"));
  CHECK_THAT(
      error_of(kPopulations + "    params: {algorithm: neat}\n"),
      Contains(at_line(4)) && Contains("'populations[0].params.algorithm'") && Contains("'neat' is not ens3 or cmaes"));
  CHECK_THAT(error_of(kPopulations + "    params: {algorithm: cmaes, target_size: 3}\n"),
             Contains("algorithm cmaes needs at least 5 candidates"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  seeding: random\n"),
             Contains(at_line(5)) && Contains("'evaluation.seeding'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  combine: max\n"),
             Contains(at_line(5)) && Contains("'evaluation.combine'"));
}

TEST_CASE("missing required parts are errors naming where they are missing", "[run][config][errors]") {
  CHECK_THAT(error_of("seed: 3\n"), Contains("'populations'") && Contains("needs a list of populations"));
  CHECK_THAT(error_of("populations: []\n"), Contains("'populations'"));
  CHECK_THAT(error_of("populations:\n  - {empty: {outputs: [v.cmd]}}\n"),
             Contains(at_line(2)) && Contains("'populations[0]'") && Contains("'name'"));
  CHECK_THAT(error_of("populations:\n  - {name: solo}\n"),
             Contains(at_line(2)) && Contains("'populations[0]'") && Contains("needs 'start'"));
  CHECK_THAT(error_of("populations:\n  - name: solo\n    empty: {inputs: [x.sense]}\n"),
             Contains(at_line(3)) && Contains("'populations[0].empty'") && Contains("'outputs'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fitness:\n    - {channel: x}\n"),
             Contains(at_line(6)) && Contains("'evaluation.fitness[0]'") && Contains("'kind'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fitness:\n    - {kind: sum}\n"),
             Contains(at_line(6)) && Contains("'evaluation.fitness[0]'") && Contains("'channel'"));
  CHECK_THAT(
      error_of(kPopulations + "evaluation:\n  fitness:\n    - {kind: course_speed, channel: x}\n"),
      Contains(at_line(6)) && Contains("'evaluation.fitness[0]'") && Contains("course_speed needs a 'distance'"));
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fitness:\n    - {kind: course_speed, channel: x, distance: -1}\n"),
             Contains("distance"));
  const auto ok =
      parse(kPopulations + "evaluation:\n  fitness:\n    - {kind: course_speed, channel: x, distance: 1.5}\n");
  REQUIRE(ok.evaluation.terms.size() == 1);
  CHECK(ok.evaluation.terms[0].kind == hinton::TermKind::CourseSpeed);
  CHECK(ok.evaluation.terms[0].distance == 1.5);
  // free_hz: on direction_changes only, not negative.
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  fitness:\n    - {kind: sum, channel: x, free_hz: 4}\n"),
             Contains(at_line(6)) && Contains("'evaluation.fitness[0].free_hz'") && Contains("direction_changes only"));
  CHECK_THAT(
      error_of(kPopulations + "evaluation:\n  fitness:\n    - {kind: direction_changes, channel: x, free_hz: -1}\n"),
      Contains("free_hz"));
  const auto rhythm =
      parse(kPopulations + "evaluation:\n  fitness:\n    - {kind: direction_changes, channel: x, free_hz: 4}\n");
  CHECK(rhythm.evaluation.terms.at(0).free_hz == 4.0);
}

TEST_CASE("warmup_steps must be below steps", "[run][config][errors]") {
  const auto m = error_of(kPopulations + "evaluation:\n  steps: 100\n  warmup_steps: 100\n");
  CHECK_THAT(m, Contains(at_line(5)) && Contains("'evaluation'") && Contains("warmup_steps must be below steps"));
  // With the default steps (1250).
  CHECK_THAT(error_of(kPopulations + "evaluation:\n  warmup_steps: 1250\n"), Contains("warmup_steps"));
  CHECK(parse(kPopulations + "evaluation:\n  steps: 100\n  warmup_steps: 99\n").evaluation.warmup_steps == 99);
}

TEST_CASE("start networks: a missing file, or start and empty together, are errors", "[run][config][errors]") {
  const auto missing = error_of("populations:\n  - name: solo\n    start: networks/nope.json\n");
  CHECK_THAT(missing, Contains(at_line(3)) && Contains("'populations[0].start'") && Contains("nope.json"));
  const auto in_list = error_of("populations:\n  - name: solo\n    start: [networks/osc.json, nope2.json]\n");
  CHECK_THAT(in_list, Contains(at_line(3)) && Contains("'populations[0].start[1]'") && Contains("nope2.json"));
  const auto both =
      error_of("populations:\n  - name: solo\n    start: networks/osc.json\n    empty: {outputs: [v.cmd]}\n");
  CHECK_THAT(both, Contains(at_line(2)) && Contains("'populations[0]'") && Contains("not both"));
  // Relative to the experiment's directory: networks/osc.json is testdata/networks/osc.json.
  const auto ok = parse("populations:\n  - name: solo\n    start: [networks/osc.json, networks/osc.json]\n");
  CHECK(ok.evolution.populations[0].start.size() == 2);
}

TEST_CASE("bad ENS3 parameters are errors with validation_errors' message", "[run][config][errors]") {
  const auto m = error_of(kPopulations + "    params: {p_bias: 1.5}\n");
  CHECK_THAT(m, Contains(at_line(4)) && Contains("'populations[0].params'") &&
                    Contains("p_bias = 1.5: must be a probability in [0, 1]"));
  CHECK_THAT(error_of(kPopulations + "    params: {target_size: 10, max_size: 5}\n"),
             Contains(at_line(4)) && Contains("max_size"));
  CHECK_THAT(error_of(kPopulations + "    params: {max_hidden: -1}\n"),
             Contains(at_line(4)) && Contains("'populations[0].params.max_hidden'") && Contains("negative"));
}

TEST_CASE("blueprint errors name the blueprint entry and its line", "[run][config][errors]") {
  SECTION("not a list") {
    CHECK_THAT(error_of(kPopulations + "blueprint: {population: solo}\n"),
               Contains(at_line(4)) && Contains("'blueprint'") && Contains("list"));
  }
  SECTION("incomplete instance") {
    CHECK_THAT(error_of(kPopulations + "blueprint:\n  - {population: solo}\n"),
               Contains(at_line(5)) && Contains("'blueprint[0]'") && Contains("'instance'"));
  }
  SECTION("unknown population") {
    const auto m = error_of(kPopulations +
                            "blueprint:\n  - {population: solo, instance: a}\n"
                            "  - {population: ghost, instance: b}\n");
    CHECK_THAT(m, Contains("mem.yaml") && Contains("unknown population 'ghost'"));
    // The entry and its line, like every other error of the file.
    CHECK_THAT(m, Contains(at_line(6)) && Contains("blueprint[1]"));
  }
}

TEST_CASE("repeated keys are errors, not silently resolved", "[run][config][errors]") {
  // YAML requires unique keys; yaml-cpp keeps both, and the reader would see only the first.
  const auto m = error_of(kPopulations + "seed: 1\nseed: 2\n");
  CHECK_THAT(m, Contains(at_line(5)) && Contains("'seed'"));
}

TEST_CASE("a list or a mapping as a key is an error naming where, not a crash", "[run][config][errors]") {
  // Found by the experiment fuzzer: `{population: x, {leg: lh}}` is valid YAML with a mapping as a key.
  const auto m = error_of(kPopulations + "blueprint:\n  - {population: solo, {leg: lh}}\n");
  CHECK_THAT(m, Contains(at_line(5)) && Contains("blueprint[0]") && Contains("a key must be a plain name"));
  const auto s =
      error_of(kPopulations + "blueprint:\n  - {population: solo, instance: s, substitutions: {[a, b]: c}}\n");
  CHECK_THAT(s, Contains("blueprint[0].substitutions") && Contains("a key must be a plain name"));
  CHECK_THAT(error_of("? [a, b]\n: 1\n" + kPopulations), Contains("a key must be a plain name"));
}

TEST_CASE("malformed YAML is an error with its line", "[run][config][errors]") {
  const auto m = error_of(kPopulations + "evaluation:\n  steps: [1, 2\n  trials: 1\n");
  CHECK_THAT(m, Contains("mem.yaml:") && Contains("malformed YAML"));
  // yaml-cpp reports the flow sequence's end, which lies in lines 5..7 of this text.
  const bool line_ok = m.find(at_line(5)) != std::string::npos || m.find(at_line(6)) != std::string::npos ||
                       m.find(at_line(7)) != std::string::npos;
  CHECK(line_ok);
  CHECK_THAT(error_of("populations:\n  - name: a\n   bad indent: 1\n"),
             Contains("mem.yaml:3:") && Contains("malformed"));
}

TEST_CASE("load_experiment: a missing file is an InputError naming it", "[run][config][errors]") {
  try {
    evosun::load_experiment("/nonexistent/experiment-xyz.yaml");
    FAIL("no error");
  } catch (const isee::InputError& e) {
    CHECK_THAT(std::string(e.what()), Contains("experiment-xyz.yaml"));
  }
}
