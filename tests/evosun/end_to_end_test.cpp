// ENS3 without physics: evolve networks that track a target signal, scored by a naive
// eq. 2.1 simulation written in the test.
#include <catch2/catch.hpp>

#include <cmath>

#include "evolution_fixture.hpp"

using namespace evosun;
using namespace evosun::test;

namespace {

// 100 * (1 - normalised squared error) of output `out` tracking tanh(0.8 a(t) - 0.5 b(t)) one
// step later, with a = sin(0.21 t + phase), b = cos(0.13 t); an empty network scores about 0.
double tracking_fitness(const Genome& net, const std::string& a, const std::string& b, const std::string& out,
                        double phase) {
  NaiveNet sim(net);
  double err = 0.0, energy = 0.0, target = 0.0;
  for (int t = 0; t < 120; ++t) {
    const double va = std::sin(0.21 * t + phase), vb = std::cos(0.13 * t);
    const double y = sim.step({{a, va}, {b, vb}}, out);
    if (t > 0) err += (y - target) * (y - target), energy += target * target;
    target = std::tanh(0.8 * va - 0.5 * vb);
  }
  return 100.0 * (1.0 - err / energy);
}

Ens3Params tracking_params() {
  Ens3Params p = default_ens3_params();
  p.target_size = 30;
  p.max_size = 120;
  p.gamma = 1.0;
  p.p_insert_neuron = 0.02;
  p.p_insert_synapse = 0.1;
  p.p_delete_neuron = 0.05;
  p.p_delete_synapse = 0.05;
  p.p_weight = 0.5;
  p.sigma_weight = 0.3;
  p.p_bias = 0.3;
  p.sigma_bias = 0.1;
  p.cost_neuron = 0.05;
  p.cost_synapse = 0.02;
  return p;
}

struct TrackingEvaluator : Evaluator {
  std::vector<EvalResult> evaluate(std::span<const EvalTask> tasks) override {
    std::vector<EvalResult> out;
    for (const auto& t : tasks) {
      const double phase = isee::Rng(t.seed).uniform(0.0, 6.283);  // the trial seed moves the input
      double f = 0.0;
      for (const auto& [a, b, o] : channels) f += tracking_fitness(t.network, a, b, o, phase);
      out.push_back({t.id, f / static_cast<double>(channels.size())});
    }
    return out;
  }
  std::vector<std::tuple<std::string, std::string, std::string>> channels;
};

}  // namespace

TEST_CASE("ENS3 from an empty network learns to track a target signal", "[evosun][e2e]") {
  for (std::uint64_t seed : {31, 32, 33}) {
    EvolutionConfig c;
    c.populations.push_back({"net", tracking_params(), {make_genome(2, 1)}});
    Evolution evo(c, seed);
    TrackingEvaluator eval;
    eval.channels = {{"in0", "in1", "out0"}};
    std::vector<double> best;
    for (int g = 0; g < 30; ++g) best.push_back(*run_generation(evo, eval).populations[0].best.system_fitness);
    INFO("seed " << seed << " best system fitness: generation 0 " << best.front() << ", generation 29 " << best.back());
    CHECK(best.back() > 85.0);
    CHECK(best.back() > best.front() + 30.0);
  }
}

TEST_CASE("co-evolution: two leg instances and a drive module improve together", "[evosun][e2e]") {
  Genome leg = make_genome(0, 0);
  leg.neurons = {{0, Role::Input, 0.0, "$leg.a", ""},
                 {1, Role::Input, 0.0, "$leg.b", ""},
                 {2, Role::Input, 0.0, "@drive", ""},
                 {3, Role::Output, 0.0, "$leg.out", ""}};
  Genome drive;
  drive.neurons = {{0, Role::Hidden, 0.0, "@drive", ""}};
  EvolutionConfig c;
  c.populations.push_back({"leg", tracking_params(), {leg}});
  Ens3Params drive_params = tracking_params();
  drive_params.target_size = 10;
  c.populations.push_back({"drive", drive_params, {drive}});
  c.blueprint = {{{"leg", "left", {{"leg", "l"}}}, {"leg", "right", {{"leg", "r"}}}, {"drive", "drive", {}}}};
  c.pairing = PairingPolicy::Index;
  Evolution evo(c, 17);
  TrackingEvaluator eval;
  eval.channels = {{"l.a", "l.b", "l.out"}, {"r.a", "r.b", "r.out"}};
  std::vector<double> best;
  for (int g = 0; g < 30; ++g) best.push_back(*run_generation(evo, eval).populations[0].best.system_fitness);
  INFO("leg population best: generation 0 " << best.front() << ", generation 29 " << best.back());
  CHECK(best.back() > 80.0);
  CHECK(best.back() > best.front() + 30.0);
  // The drive's port neuron survives every generation (ports are never deleted).
  for (const auto& m : evo.state().populations[1].members) CHECK(m.genome.neurons.front().name == "@drive");
}
