#include <catch2/catch.hpp>

#include <bit>
#include <cstring>

#include "evolution_fixture.hpp"

using namespace evosun;
using namespace evosun::test;

namespace {

// Submits every result of the generation in an order drawn from `order_seed`.
void evaluate_shuffled(Evolution& evo, std::uint64_t order_seed) {
  auto tasks = evo.tasks();
  isee::Rng rng(order_seed);
  for (std::size_t i = tasks.size(); i > 1; --i) std::swap(tasks[i - 1], tasks[rng.below(i)]);
  for (const auto& t : tasks) {
    evo.submit({t.id, fingerprint_fitness(t)});
    if (rng.chance(0.2)) evo.submit({t.id, fingerprint_fitness(t)});  // a retried lease
  }
}

std::uint64_t fnv(std::uint64_t h, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) h = (h ^ ((v >> (8 * i)) & 0xff)) * 0x100000001b3ull;
  return h;
}

// Hash over everything numeric that evolution produces: ids, ages, structure, weights, biases.
std::uint64_t state_hash(const EvolutionState& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  h = fnv(h, s.generation);
  for (const auto& pop : s.populations) {
    h = fnv(h, pop.next_id);
    for (const auto& m : pop.members) {
      h = fnv(fnv(fnv(h, m.id), m.age), m.parent);
      for (const auto& n : m.genome.neurons) h = fnv(fnv(h, n.id), std::bit_cast<std::uint64_t>(n.bias));
      for (const auto& syn : m.genome.synapses)
        h = fnv(fnv(fnv(h, syn.source), syn.target), std::bit_cast<std::uint64_t>(syn.weight));
    }
  }
  return h;
}

}  // namespace

TEST_CASE("generations do not depend on result order or duplicates", "[evosun][determinism]") {
  for (PairingPolicy pairing : {PairingPolicy::Best, PairingPolicy::Index}) {
    Evolution a(quadruped_config(pairing), 99);
    Evolution b(quadruped_config(pairing), 99);
    for (int g = 0; g < 5; ++g) {
      evaluate_shuffled(a, 1000 + g);
      evaluate_shuffled(b, 2000 + g);
      REQUIRE(a.state() == b.state());
      const auto sa = a.advance();
      const auto sb = b.advance();
      REQUIRE(sa == sb);
      REQUIRE(a.state() == b.state());
    }
  }
}

TEST_CASE("same seed same run, other seed other run", "[evosun][determinism]") {
  FingerprintEvaluator eval;
  auto run = [&](std::uint64_t seed) {
    Evolution evo(single_population_config(12), seed);
    for (int g = 0; g < 4; ++g) run_generation(evo, eval);
    return evo.state();
  };
  CHECK(run(3) == run(3));
  CHECK(run(3) != run(4));
}

TEST_CASE("a copied state resumes bit-identically, also mid-generation", "[evosun][determinism][checkpoint]") {
  FingerprintEvaluator eval;
  Evolution original(quadruped_config(PairingPolicy::Best), 123);
  for (int g = 0; g < 3; ++g) run_generation(original, eval);
  // Half of generation 3's results are in when the checkpoint is taken.
  const auto tasks = original.tasks();
  for (std::size_t k = 0; k < tasks.size() / 2; ++k) original.submit({tasks[k].id, fingerprint_fitness(tasks[k])});
  const EvolutionState checkpoint = original.state();
  Evolution resumed(checkpoint);
  CHECK(resumed.state() == original.state());
  CHECK(resumed.tasks() == original.tasks());
  for (Evolution* evo : {&original, &resumed})
    for (std::size_t k = tasks.size() / 2; k < tasks.size(); ++k)
      evo->submit({tasks[k].id, fingerprint_fitness(tasks[k])});
  REQUIRE(original.advance() == resumed.advance());
  for (int g = 0; g < 3; ++g) REQUIRE(run_generation(original, eval) == run_generation(resumed, eval));
  CHECK(original.state() == resumed.state());

  EvolutionState broken = checkpoint;
  broken.results.pop_back();
  CHECK_THROWS_WITH(Evolution(broken), Catch::Contains("result slots"));
  broken = checkpoint;
  broken.partners.clear();
  CHECK_THROWS_WITH(Evolution(broken), Catch::Contains("partners for 3 populations"));
}

TEST_CASE("golden hash of a fixed-seed run", "[evosun][determinism]") {
  // Guards the exact random streams (derive_seed coordinates, operator order, draw order): a
  // change here changes every evolution run, and resumed old runs would diverge. Update the
  // constant only together with a note in docs/ens3.md.
  FingerprintEvaluator eval;
  Evolution evo(single_population_config(10), 2026);
  for (int g = 0; g < 3; ++g) run_generation(evo, eval);
  CHECK(state_hash(evo.state()) == 0x37f26e4e8caeccc9ull);
}
