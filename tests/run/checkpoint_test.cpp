// The checkpoint codec: a real mid-run EvolutionState (three populations, a blueprint with a port
// and substitutions, two trials, results partially filled) survives encode/decode exactly, and
// damaged or foreign bytes are InputErrors.
#include <catch2/catch.hpp>

#include <cmath>

#include "common/app.hpp"
#include "evosun/store/checkpoint.hpp"
#include "proto/run.pb.h"
#include "tests/run/run_fixture.hpp"

using Catch::Matchers::Contains;

namespace {

// The state after `generations` generations plus every other result of the next one.
evosun::EvolutionState mid_run_state(std::size_t generations) {
  runtest::FakeRun run;
  evosun::Evolution evo(run.experiment.evolution, run.experiment.seed);
  for (std::size_t g = 0; g < generations; ++g) evosun::run_generation(evo, run.evaluator, run.combining());
  const auto tasks = evo.tasks();
  const auto results = evosun::credited_results(tasks, run.evaluator.evaluate(tasks), run.combining());
  for (std::size_t i = 0; i < results.size(); i += 2) evo.submit(results[i]);
  return evo.state();
}

std::string message_of(const std::string& bytes) {
  try {
    evosun::decode_checkpoint(bytes);
  } catch (const isee::InputError& e) {
    return e.what();
  }
  FAIL("no InputError");
  return {};
}

}  // namespace

TEST_CASE("checkpoint round trip of a mid-run state is exact", "[run][checkpoint]") {
  const auto state = mid_run_state(3);
  // The state exercises what the codec must carry.
  REQUIRE(state.generation == 3);
  REQUIRE(state.populations.size() == 3);
  REQUIRE(state.blueprint.instances.size() == 3);
  REQUIRE(state.trials == 2);
  REQUIRE(state.seeding == evosun::TrialSeeding::PerGroup);
  REQUIRE(state.results.size() >= 4);
  std::size_t present = 0;
  for (const auto& r : state.results) present += r.has_value();
  REQUIRE(present > 0);
  REQUIRE(present < state.results.size());
  bool grown = false;  // variation happened: some genome has synapses
  for (const auto& m : state.populations[0].members) grown = grown || !m.genome.synapses.empty();
  REQUIRE(grown);

  const auto bytes = evosun::encode_checkpoint(state);
  const auto back = evosun::decode_checkpoint(bytes);
  CHECK(back == state);
  // (The bytes themselves need not repeat: protobuf writes map entries in hash order.)
}

TEST_CASE("checkpoint round trip keeps optional fitness, special doubles and every parameter", "[run][checkpoint]") {
  auto state = mid_run_state(1);
  auto& m = state.populations[0].members;
  REQUIRE(m.size() >= 2);
  m[0].fitness = -0.0;
  m[0].system_fitness = std::nullopt;
  m[1].fitness = 1e-310;  // subnormal
  m[1].system_fitness = -123.456789012345678;
  m[1].age = 17;
  m[1].remembered_fitness = 42.125;
  state.populations[1].params.gamma = 0.1 + 0.2;  // not a short decimal
  state.populations[1].params.max_synapses = 123456789;
  state.populations[2].params.freeze = evosun::Freeze::Structure;
  state.populations[1].params.freeze = evosun::Freeze::Ports;
  state.populations[0].params.port_wiring = evosun::PortWiring::Interneuron;
  state.blueprint.instances[0].substitutions = {{"a", "x"}, {"bb", "$y"}};
  state.results.back() = -0.0;
  state.first_task_id = (1ull << 60) + 3;
  state.run_seed = ~0ull;

  const auto back = evosun::decode_checkpoint(evosun::encode_checkpoint(state));
  CHECK(back == state);
  REQUIRE(back.populations[0].members[0].fitness.has_value());
  CHECK(std::signbit(*back.populations[0].members[0].fitness));
  CHECK_FALSE(back.populations[0].members[0].system_fitness.has_value());
  CHECK_FALSE(back.populations[0].members[0].remembered_fitness.has_value());
  CHECK(back.populations[0].members[1].remembered_fitness == 42.125);
  CHECK(std::signbit(*back.results.back()));
  // A resumed Evolution accepts the decoded state.
  CHECK_NOTHROW(evosun::Evolution(evosun::decode_checkpoint(evosun::encode_checkpoint(mid_run_state(2)))));
}

TEST_CASE("damaged or foreign checkpoint bytes are InputErrors", "[run][checkpoint][errors]") {
  SECTION("garbage") { CHECK_THAT(message_of("\xff\xff\xff\xff garbage"), Contains("checkpoint")); }
  SECTION("truncated in the middle of a field") {
    const auto bytes = evosun::encode_checkpoint(mid_run_state(1));
    // The populations are nearly all of the bytes, so the middle lies inside a length-delimited
    // population message whose prefix promises more than is left.
    CHECK_THAT(message_of(bytes.substr(0, bytes.size() / 2)), Contains("checkpoint"));
  }
  SECTION("empty bytes: no pairing or seeding") { CHECK_THAT(message_of(""), Contains("pairing or seeding")); }
  SECTION("unknown names and missing parameters") {
    isee::run::v1::Checkpoint c;
    REQUIRE(c.ParseFromString(evosun::encode_checkpoint(mid_run_state(0))));
    auto bad = c;
    bad.set_pairing("worst");
    CHECK_THAT(message_of(bad.SerializeAsString()), Contains("pairing"));
    bad = c;
    bad.mutable_populations(1)->set_freeze("maybe");
    CHECK_THAT(message_of(bad.SerializeAsString()), Contains("'aux'") && Contains("maybe"));
    bad = c;
    bad.mutable_populations(0)->mutable_params()->erase("p_bias");
    CHECK_THAT(message_of(bad.SerializeAsString()), Contains("'drive'") && Contains("p_bias"));
    bad = c;
    bad.mutable_populations(0)->mutable_members(0)->set_remembered_fitness(std::nan(""));
    CHECK_THAT(message_of(bad.SerializeAsString()), Contains("'drive'") && Contains("remembered fitness"));
    bad = c;
    (*bad.mutable_populations(0)->mutable_params())["port_wiring"] = 5;
    CHECK_THAT(message_of(bad.SerializeAsString()), Contains("'drive'") && Contains("unknown port_wiring 5"));
    // port_wiring came later: a checkpoint without it resumes with open wiring.
    auto before_rule = c;
    before_rule.mutable_populations(0)->mutable_params()->erase("port_wiring");
    CHECK(evosun::decode_checkpoint(before_rule.SerializeAsString()).populations[0].params.port_wiring ==
          evosun::PortWiring::Open);
    // fitness_memory came later: a checkpoint without it resumes with the default.
    auto older = c;
    older.mutable_populations(0)->mutable_params()->erase("fitness_memory");
    CHECK(evosun::decode_checkpoint(older.SerializeAsString()).populations[0].params.fitness_memory == 0.0);
    bad = c;
    // A genome whose synapse points at a neuron that does not exist.
    auto* syn = bad.mutable_populations(0)->mutable_members(0)->mutable_genome()->add_synapses();
    syn->set_source(999);
    syn->set_target(998);
    syn->set_weight(1.0);
    CHECK_THAT(message_of(bad.SerializeAsString()), Contains("'drive'"));
  }
}
