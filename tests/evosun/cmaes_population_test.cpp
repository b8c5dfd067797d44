// algorithm: cmaes - a population that CMA-ES varies: it climbs a known optimum over the weights
// and biases of its fixed start topology, keeps that structure, resumes bit-identically (also
// through a checkpoint), and refuses what it cannot do.
#include <catch2/catch.hpp>

#include "evolution_fixture.hpp"
#include "evosun/core/cmaes_population.hpp"
#include "evosun/store/checkpoint.hpp"

using namespace evosun;
using namespace evosun::test;

namespace {

// Best at every weight 0.5 and every non-input bias -0.3.
struct BowlEvaluator : Evaluator {
  std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks) override {
    std::vector<EvalResult> out;
    for (const auto& t : tasks) {
      double f = 0;
      for (const auto& s : t.network.synapses) f -= (s.weight - 0.5) * (s.weight - 0.5);
      for (const auto& n : t.network.neurons)
        if (n.role != hinton::Role::Input) f -= (n.bias + 0.3) * (n.bias + 0.3);
      out.push_back({t.id, f});
    }
    return out;
  }
};

EvolutionConfig cmaes_config(std::size_t candidates = 8) {
  EvolutionConfig c;
  Ens3Params p = small_params(candidates);
  p.algorithm = Algorithm::Cmaes;
  p.cost_neuron = p.cost_synapse = 0;
  c.populations.push_back({"net", p, {make_dense_genome(2, 1, 1, 0.1)}});
  return c;
}

}  // namespace

TEST_CASE("cmaes population: the parameters of a genome are its weights, then its non-input biases",
          "[evosun][cmaes]") {
  Genome g = make_dense_genome(2, 1, 1, 0.1);
  const auto v = genome_parameters(g);
  CHECK(v.size() == g.synapses.size() + 2);  // one hidden and one output bias
  std::vector<double> w(v.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = 0.1 * static_cast<double>(i);
  const auto h = with_parameters(g, w);
  CHECK(genome_parameters(h) == w);
  CHECK(h.synapses.size() == g.synapses.size());
  CHECK_THROWS_AS(with_parameters(g, std::vector<double>(v.size() + 1)), std::invalid_argument);
}

TEST_CASE("cmaes population: CMA-ES climbs to a known optimum, the structure untouched", "[evosun][cmaes]") {
  Evolution evo(cmaes_config(), 3);
  const Genome start = make_dense_genome(2, 1, 1, 0.1);
  REQUIRE(evo.state().populations[0].members.size() == 8);
  BowlEvaluator bowl;
  double first_best = 0, last_best = 0;
  for (int g = 0; g < 80; ++g) {
    const auto stats = run_generation(evo, bowl);
    (g == 0 ? first_best : last_best) = stats.populations[0].best.fitness.value();
    for (const auto& m : evo.state().populations[0].members) {
      CHECK(m.genome.synapses.size() == start.synapses.size());
      CHECK(m.genome.neurons.size() == start.neurons.size());
      CHECK(m.born == evo.generation());
    }
    CHECK(evo.state().populations[0].members.size() == 8);
  }
  CHECK(first_best < -0.5);
  CHECK(last_best > -1e-3);  // every parameter within a few hundredths of its optimum
  const auto& last = evo.state().populations[0].members.back();
  CHECK(last.id == 8 * 81);  // 8 new candidates per generation, ids never reused
}

TEST_CASE("cmaes population: a resumed run continues bit-identically, also through a checkpoint", "[evosun][cmaes]") {
  BowlEvaluator bowl;
  Evolution straight(cmaes_config(), 11);
  for (int g = 0; g < 12; ++g) run_generation(straight, bowl);
  Evolution first(cmaes_config(), 11);
  for (int g = 0; g < 5; ++g) run_generation(first, bowl);
  Evolution resumed(decode_checkpoint(encode_checkpoint(first.state())));
  REQUIRE(resumed.state() == first.state());
  for (int g = 0; g < 7; ++g) run_generation(resumed, bowl);
  CHECK(resumed.state().populations[0].members == straight.state().populations[0].members);
  // pagmo's archive holds a word it never initialises; the candidates it draws are what counts.
  Evolution other_seed(cmaes_config(), 12);
  CHECK(other_seed.state().populations[0].members != Evolution(cmaes_config(), 11).state().populations[0].members);
}

TEST_CASE("cmaes population: co-evolves beside ENS3 populations", "[evosun][cmaes]") {
  EvolutionConfig c = quadruped_config(PairingPolicy::Alternating);
  c.populations[0].params.algorithm = Algorithm::Cmaes;  // fore legs by CMA-ES, hind legs by ENS3
  Evolution evo(c, 5);
  FingerprintEvaluator fingerprint;
  for (int g = 0; g < 4; ++g) {
    const auto stats = run_generation(evo, fingerprint);
    CHECK(stats.populations[0].size == 6);
  }
  CHECK(evo.state().populations[0].search_state.size() > 0);
  CHECK(evo.state().populations[1].search_state.empty());
}

TEST_CASE("cmaes population: what it cannot do is refused, naming why", "[evosun][cmaes][errors]") {
  auto c = cmaes_config(4);
  CHECK_THROWS_WITH(Evolution(c, 1), Catch::Contains("algorithm cmaes needs at least 5 candidates"));
  c = cmaes_config();
  c.populations[0].params.freeze = Freeze::Structure;
  CHECK_THROWS_WITH(Evolution(c, 1), Catch::Contains("freeze must be none"));
  c = cmaes_config();
  c.populations[0].start.push_back(c.populations[0].start[0]);
  CHECK_THROWS_WITH(Evolution(c, 1), Catch::Contains("starts from one network, not 2"));
  Evolution evo(cmaes_config(), 1);
  auto p = evo.state().populations[0].params;
  p.algorithm = Algorithm::Ens3;
  CHECK_THROWS_WITH(evo.set_params("net", p), Catch::Contains("algorithm cannot change during a run"));
  p = evo.state().populations[0].params;
  p.target_size = 9;
  CHECK_THROWS_WITH(evo.set_params("net", p), Catch::Contains("keeps its target_size"));
  p = evo.state().populations[0].params;
  p.cmaes_sigma = 0.1;  // takes effect in no search already drawn, but is accepted
  CHECK_NOTHROW(evo.set_params("net", p));
  // A state whose search was lost is not resumed.
  auto state = evo.state();
  state.populations[0].search_state.clear();
  CHECK_THROWS_WITH(Evolution(state), Catch::Contains("algorithm cmaes without its search state"));
}
