#pragma once
// Evolution set-ups and deterministic fake evaluators shared by the evolution tests.
#include <cmath>
#include <map>
#include <span>
#include <vector>

#include "coevolution_fixture.hpp"
#include "common/rng.hpp"
#include "evosun/core/evaluator.hpp"
#include "test_support.hpp"

namespace evosun::test {

// Fitness that depends on every weight and bias of the assembled network and on the trial seed,
// so any difference in state shows up; cheap and deterministic.
inline double fingerprint_fitness(const EvalTask& task) {
  double f = 0.0;
  for (const auto& n : task.network.neurons) f += std::sin(1.0 + n.bias * (n.id + 1));
  for (const auto& s : task.network.synapses) f += std::cos(s.weight * (s.source + 2.0 * s.target + 1.0));
  isee::Rng noise(task.seed);
  return 10.0 * f + noise.normal();
}

struct FingerprintEvaluator : Evaluator {
  std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks) override {
    std::vector<EvalResult> out;
    for (const auto& t : tasks) out.push_back({t.id, fingerprint_fitness(t)});
    return out;
  }
};

inline Ens3Params small_params(std::size_t target) {
  Ens3Params p = default_ens3_params();
  p.target_size = target;
  p.max_size = 4 * target;
  p.cost_neuron = p.cost_synapse = 0.01;
  return p;
}

inline EvolutionConfig single_population_config(std::size_t target = 10) {
  EvolutionConfig c;
  c.populations.push_back({"net", small_params(target), {make_genome(2, 1)}});
  return c;
}

// fore + hind legs (each instantiated twice) + a CPG, as in thesis 3.2.
inline EvolutionConfig quadruped_config(PairingPolicy pairing) {
  EvolutionConfig c;
  c.populations.push_back({"fore", small_params(6), {make_leg_genome(0.5)}});
  c.populations.push_back({"hind", small_params(4), {make_leg_genome(-0.5)}});
  Ens3Params frozen = small_params(3);
  frozen.freeze = Freeze::Full;
  c.populations.push_back({"cpg", frozen, {make_cpg_genome()}});
  c.blueprint = make_quadruped_blueprint();
  c.pairing = pairing;
  c.trials = 2;
  return c;
}

}  // namespace evosun::test
